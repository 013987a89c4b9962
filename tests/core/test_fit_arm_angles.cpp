// Bipeds in T-pose and A-pose (issue #11: arms 0 to 60 degrees down). The bundled biped's own
// rig (its FK shoulders, its own weights) poses its arms 0, 15, 30, 45 and 60 degrees below the
// horizontal (the sample stands with them 37 degrees down);
// the fit of each posed mesh must put the elbow and wrist widgets at the posed joints.
#include "core/fit/auto_fit.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/rig.h"
#include "core/widgets/widget_template.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/skinning.h"
#include "support/test_support.h"

#include <cmath>
#include <iostream>

using namespace rs;

TEST(FitArmAngles, ElbowsAndWristsFollowArmsLoweredUpTo60Degrees) {
    Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
    const WidgetTemplate biped = load_template(template_path("biped"));
    const int shoulder_l = rig.find_control("L_shoulderFk_ctrl"), shoulder_r = rig.find_control("R_shoulderFk_ctrl");
    const int elbow = rig.skeleton.find("L_elbow_jnt"), wrist = rig.skeleton.find("L_wrist_jnt");
    ASSERT_GE(shoulder_l, 0);
    ASSERT_GE(shoulder_r, 0);
    RigState state;
    state.resize(rig);
    // The sign of the shoulders' Z rotation that lowers the arm (the rig's frames decide).
    auto posed_wrist_height = [&](float z) {
        RigPose p = rest_pose(rig);
        p.channels[size_t(shoulder_l)].rotate.z = z;
        evaluate(rig, p, state);
        return joint_world(rig, state, wrist)[3].y;
    };
    const glm::vec3 shoulder_rest(rig.skeleton.joints[size_t(rig.skeleton.find("L_shoulder_jnt"))].rest[3]);
    const glm::vec3 wrist_rest(rig.skeleton.joints[size_t(wrist)].rest[3]);
    // The arm's angle below the horizontal (0: T-pose).
    auto below = [](const glm::vec3& s, const glm::vec3& w) {
        return glm::degrees(std::atan2(s.y - w.y, glm::length(glm::vec2(w.x - s.x, w.z - s.z))));
    };
    const float rest_angle = below(shoulder_rest, wrist_rest);  // the sample stands in an A-pose
    const float down = posed_wrist_height(30.0f) < posed_wrist_height(-30.0f) ? 1.0f : -1.0f;
    const int shoulder = rig.skeleton.find("L_shoulder_jnt");
    for (float angle : {0.0f, 15.0f, 30.0f, 45.0f, 60.0f}) {
        SCOPED_TRACE(angle);
        RigPose pose = rest_pose(rig);
        pose.channels[size_t(shoulder_l)].rotate.z = pose.channels[size_t(shoulder_r)].rotate.z = down * (angle - rest_angle);
        evaluate(rig, pose, state);
        const float posed_angle = below(glm::vec3(joint_world(rig, state, shoulder)[3]), glm::vec3(joint_world(rig, state, wrist)[3]));
        EXPECT_NEAR(posed_angle, angle, 2.0f);
        Mesh posed = scene.mesh;
        skin_linear(weights, rig_skinning_matrices(rig, state), scene.mesh.positions, {}, posed.positions, {});
        posed.normals.clear();
        compute_normals(posed);
        FitReport report;
        const WidgetSet fitted = place_and_fit(biped, posed, compute_bounds(posed), true, report);
        ASSERT_TRUE(report.fitted);
        const glm::vec3 e(joint_world(rig, state, elbow)[3]), w(joint_world(rig, state, wrist)[3]);
        const float de = glm::length(fitted.widgets[size_t(fitted.find("L_elbow_wdg"))].position - e) / rig.height;
        const float dw = glm::length(fitted.widgets[size_t(fitted.find("L_wrist_wdg"))].position - w) / rig.height;
        std::cout << "arms " << posed_angle << " degrees down: elbow " << de << ", wrist " << dw << " of the height from the joint\n";
        EXPECT_LT(de, 0.03f);  // 0.1% to 1.9% today
        EXPECT_LT(dw, 0.03f);  // 0.1% to 1.0% today
    }
}
