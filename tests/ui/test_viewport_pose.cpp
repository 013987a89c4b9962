// Posing from the viewport: a click on a control curve picks it, manipulator drags move and
// turn controls exactly as dragged (one undo step per drag), and the picker's layout.
#include "core/document/document.h"
#include "render/camera.h"
#include "render/rig_drawing.h"
#include "support/pose_compare.h"
#include "support/test_support.h"
#include "ui/control_picking.h"
#include "ui/manipulator.h"
#include "ui/picker_layout.h"


using namespace rs;
using rs::test::same_channels;

namespace {

constexpr int kW = 1200, kH = 800;

struct Posing {
    Document e;
    Camera camera;
    explicit Posing(const char* sample) {
        EXPECT_TRUE(e.open(bundled_sample(sample))) << e.status();
        EXPECT_TRUE(e.build_rig()) << e.status();
        e.stop_weights();  // the weights are not needed here
    }
    int control(const char* name) const { return e.rig()->find_control(name); }
    glm::vec3 joint(const char* name) const { return glm::vec3(joint_world(*e.rig(), e.rig_state(), e.rig()->skeleton.find(name))[3]); }
    glm::vec3 control_position(int c) const { return glm::vec3(e.rig_state().world[e.rig()->controls[c].node][3]); }
    glm::vec2 screen(const glm::vec3& p) const { return glm::vec2(camera.project(p, kW, kH)); }
};

}  // namespace

TEST(ViewportPose, ClickingAControlCurvePicksIt) {
    Posing p("biped");
    p.camera.set_view(View::Front);
    p.camera.frame(p.e.scene().bounds);
    int exact = 0;
    for (const char* name : {"L_legIk_ctrl", "R_armIk_ctrl", "C_chest_ctrl", "L_shoulderFk_ctrl", "C_head_ctrl"}) {
        const int c = p.control(name);
        std::vector<glm::vec3> segments;
        // A point on the curve, a quarter of the way along its first segment.
        const glm::mat4& w = p.e.rig_state().world[p.e.rig()->controls[c].node];
        control_curve_segments(p.e.rig()->controls[c], w, segments);
        ASSERT_GE(segments.size(), 2u);
        const glm::vec2 at = p.screen(glm::mix(segments[0], segments[1], 0.25f));
        const int picked = pick_control(*p.e.rig(), p.e.rig_state(), p.camera, at, kW, kH);
        EXPECT_GE(picked, 0) << name;
        exact += picked == c;
    }
    EXPECT_GE(exact, 4);
    EXPECT_EQ(pick_control(*p.e.rig(), p.e.rig_state(), p.camera, {2.0f, 2.0f}, kW, kH), -1);  // a corner: nothing
}

TEST(ViewportPose, TranslateDragMovesTheFootAndOneUndoRestoresIt) {
    Posing p("biped");
    p.camera.set_view(View::Front);
    p.camera.frame(p.e.scene().bounds);
    const int foot = p.control("L_legIk_ctrl");
    p.e.select_control(foot);
    Manipulator m;
    m.mode = ManipulatorMode::Translate;
    m.space = ManipulatorSpace::World;
    const RigPose before = p.e.pose();
    const glm::vec3 ankle = p.joint("L_ankle_jnt");
    // Grab the world-Y arrow 70% along its shaft and drag 60 pixels up in 6 moves.
    const auto handles = m.handles(p.e, p.camera, kH);
    ASSERT_EQ(handles.size(), 4u);
    const glm::vec2 grab = p.screen(glm::mix(handles[1].segments[0], handles[1].segments[1], 0.7f));
    ASSERT_TRUE(m.begin_drag(p.e, p.camera, grab, kW, kH));
    for (int i = 1; i <= 6; ++i) m.drag(p.e, p.camera, grab - glm::vec2(0.0f, 10.0f * i), kW, kH);
    m.end_drag(p.e);
    const float up = 60.0f * p.camera.pixel_size_at(p.control_position(foot), kH);
    const glm::vec3 moved = p.joint("L_ankle_jnt") - ankle;
    EXPECT_NEAR(moved.y, up, 0.02f * up);  // straight up by the dragged distance
    EXPECT_LT(std::fabs(moved.x) + std::fabs(moved.z), 1e-3f * up);
    EXPECT_GT(glm::length(p.e.pose().channels[foot].translate), 0.9f * up);
    p.e.undo();  // the whole drag is one step, restored exactly
    EXPECT_TRUE(same_channels(p.e.pose(), before));
    EXPECT_LT(glm::length(p.joint("L_ankle_jnt") - ankle), 1e-6f);
    p.e.redo();
    EXPECT_NEAR(p.joint("L_ankle_jnt").y - ankle.y, up, 0.02f * up);
}

TEST(ViewportPose, RotateDragTurnsAboutTheAxisFacingTheCamera) {
    Posing p("biped");
    p.camera.set_view(View::Front);
    p.camera.frame(p.e.scene().bounds);
    const int shoulder = p.control("L_shoulderFk_ctrl");
    p.e.select_control(shoulder);
    Manipulator m;
    m.mode = ManipulatorMode::Rotate;
    m.space = ManipulatorSpace::World;
    const glm::vec3 wrist = p.joint("L_wrist_jnt"), origin = p.control_position(shoulder);
    // The world-Z ring faces the front camera: drag a quarter of the way around it.
    const auto handles = m.handles(p.e, p.camera, kH);
    const glm::vec2 c = p.screen(origin);
    const float r = glm::length(p.screen(handles[2].segments[0]) - c);
    ASSERT_TRUE(m.begin_drag(p.e, p.camera, c + glm::vec2(r, 0.0f), kW, kH));  // 3 o'clock
    for (int i = 1; i <= 9; ++i) {  // counter-clockwise on screen, to 12 o'clock: +90 about +Z
        const float a = glm::radians(10.0f * i);
        m.drag(p.e, p.camera, c + r * glm::vec2(std::cos(a), -std::sin(a)), kW, kH);
    }
    m.end_drag(p.e);
    const glm::vec3 was = wrist - origin, now = p.joint("L_wrist_jnt") - origin;
    // +90 degrees about +Z takes the arm from pointing along +X to pointing up.
    const glm::vec3 expected = glm::vec3(-was.y, was.x, was.z);
    EXPECT_LT(glm::length(now - expected), 0.01f * glm::length(was));
}

TEST(PickerLayout, EveryControlHasItsOwnButtonLaidOutByAnatomy) {
    for (const char* sample : {"biped", "quadruped"}) {
        Posing p(sample);
        const PickerLayout layout = make_picker_layout(*p.e.rig());
        ASSERT_EQ(layout.buttons.size(), p.e.rig()->controls.size());
        for (size_t i = 0; i < layout.buttons.size(); ++i) {
            const PickerButton& a = layout.buttons[i];
            EXPECT_EQ(picker_hit(layout, a.center), a.control) << sample << " " << p.e.rig()->controls[a.control].name;
            EXPECT_GE(a.center.x - a.radius, -1e-3f);
            EXPECT_LE(a.center.x + a.radius, layout.canvas.x + 1e-3f);
            for (size_t j = i + 1; j < layout.buttons.size(); ++j)
                EXPECT_GE(glm::length(a.center - layout.buttons[j].center), a.radius + layout.buttons[j].radius - 0.5f)
                    << p.e.rig()->controls[a.control].name << " / " << p.e.rig()->controls[layout.buttons[j].control].name;
        }
        auto at = [&](const char* name) { return layout.buttons[p.control(name)].center; };
        if (std::string(sample) == "biped") {  // the front view: its left on the right, the head on top
            EXPECT_GT(at("L_armIk_ctrl").x, at("C_chest_ctrl").x);
            EXPECT_LT(at("R_armIk_ctrl").x, at("C_chest_ctrl").x);
            EXPECT_LT(at("C_head_ctrl").y, at("C_chest_ctrl").y);
            EXPECT_LT(at("C_chest_ctrl").y, at("L_legIk_ctrl").y);
            EXPECT_GT(at("L_index1_ctrl").y, 250.0f);  // in the hand inset below the body
        } else {  // the side view: the head to the right of the tail
            EXPECT_GT(at("C_head_ctrl").x, at("C_tail1_ctrl").x);
            EXPECT_LT(at("C_head_ctrl").y, at("L_frontLegIk_ctrl").y);
        }
    }
}
