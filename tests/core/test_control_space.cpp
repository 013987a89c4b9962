// Manipulator math: a drag in the world becomes channel values that move or turn the control
// exactly as dragged, for FK, IK, pivoted and space-switched controls on both sides.
#include "core/pose/control_space.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "support/test_support.h"

using namespace rs;

namespace {

struct Posed {
    Rig rig;
    RigPose pose;
    RigState state;
    explicit Posed(const char* sample) : rig(build_scene_rig(open_scene(bundled_sample(sample))).result.rig), pose(rest_pose(rig)) {
        state.resize(rig);
        // A pose away from rest, so spaces are not the identity.
        for (size_t c = 0; c < rig.controls.size(); ++c)
            if (rig.controls[c].rotate) pose.channels[c].rotate = {7.0f, -11.0f, 5.0f};
        evaluate(rig, pose, state);
    }
    glm::mat4 world(int c) const { return state.world[rig.controls[c].node]; }
};

float angle_between(const glm::mat4& a, const glm::mat4& b) {
    // 2 asin |v| of the relative rotation: precise for small angles, unlike acos of a dot.
    const glm::quat rel = glm::normalize(glm::quat_cast(glm::transpose(glm::mat3(a)) * glm::mat3(b)));
    return glm::degrees(2.0f * std::asin(std::min(1.0f, glm::length(glm::vec3(rel.x, rel.y, rel.z)))));
}

}  // namespace

TEST(ControlSpace, TranslateDragMovesTheControlByTheWorldDelta) {
    for (const char* sample : {"biped", "quadruped"}) {
        Posed p(sample);
        int checked = 0;
        for (size_t c = 0; c < p.rig.controls.size(); ++c) {
            // The body's pivot moves the point the body turns about, so with the body turned it
            // moves the body too (Maya's rotate pivot without compensation).
            if (!p.rig.controls[c].translate || p.rig.controls[c].kind == "pivot") continue;
            const glm::vec3 before(p.world(int(c))[3]);
            const glm::vec3 delta = glm::vec3(0.03f, 0.05f, -0.02f) * p.rig.height;
            const glm::quat space = control_space_rotation(p.rig, p.pose, p.state, int(c));
            p.pose.channels[c].translate = translate_by(space, p.pose.channels[c].translate, delta);
            evaluate(p.rig, p.pose, p.state);
            const glm::vec3 after(p.world(int(c))[3]);
            EXPECT_LT(glm::length(after - before - delta), 1e-5f * p.rig.height) << sample << " " << p.rig.controls[c].name;
            ++checked;
        }
        EXPECT_GE(checked, 6) << sample;  // IK ends, poles, body, hips, chest...
    }
}

TEST(ControlSpace, RotateDragTurnsTheControlAboutTheWorldAxis) {
    for (const char* sample : {"biped", "quadruped"}) {
        Posed p(sample);
        for (size_t c = 0; c < p.rig.controls.size(); ++c) {
            const RigControl& ctrl = p.rig.controls[c];
            if (!ctrl.rotate) continue;
            const glm::mat4 before = p.world(int(c));
            const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
            const glm::quat space = control_space_rotation(p.rig, p.pose, p.state, int(c));
            p.pose.channels[c].rotate = rotate_by(space, ctrl, p.pose.channels[c].rotate, axis, 25.0f);
            evaluate(p.rig, p.pose, p.state);
            const glm::mat4 expected = glm::mat4_cast(glm::angleAxis(glm::radians(25.0f), axis)) * glm::mat4(glm::mat3(before));
            EXPECT_LT(angle_between(p.world(int(c)), expected), 1e-2f) << sample << " " << ctrl.name;
        }
    }
}

// IK controls mirror by orientation: translate Y lifts a foot on both sides, and
// the mirrored pose of a lift keeps Y and Z and negates X. Rotations of the feet's pivots
// (roll, bank) still mirror with the same numbers.
TEST(ControlSpace, IkControlsMirrorByOrientation) {
    for (const char* sample : {"biped", "quadruped"}) {
        Posed p(sample);
        p.pose = rest_pose(p.rig);
        evaluate(p.rig, p.pose, p.state);
        for (const RigControl& c : p.rig.controls) {
            if (c.kind != "ik" || c.side != Side::Right) continue;
            const glm::mat3 r(p.state.world[c.node]);
            const glm::mat3 l(p.state.world[p.rig.controls[p.rig.find_control("L" + c.name.substr(1))].node]);
            // The right frame is the left one reflected (M L M): Y and Z mirror, X flips back.
            const glm::mat3 m(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
            const glm::mat3 expected = m * l * m;
            for (int k = 0; k < 3; ++k) EXPECT_LT(glm::length(r[k] - expected[k]), 1e-4f) << sample << " " << c.name << " axis " << k;
            if (c.module.find("eg") != std::string::npos) {  // feet: Y up (hands keep the wrist's frame)
                EXPECT_GT(r[1].y, 0.99f) << c.name << ": translate Y must point up";
            }
        }
    }
}
