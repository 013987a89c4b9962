// Pluggable step kinds: a CustomStep runs the function a module supplies over its flat
// parameters, in program order, and survives copies of the rig.
#include "core/rig/evaluate.h"
#include "core/rig/rig_builder.h"

#include <gtest/gtest.h>

using namespace rs;

namespace {

// ints: source node, output node, attribute; floats: a scale. world[out] = world[source]
// moved up by attribute * scale.
void lift(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& s) {
    const std::span<const int> p = step_ints(rig, step);
    const std::span<const float> f = step_floats(rig, step);
    glm::mat4 m = s.world[size_t(p[0])];
    m[3].y += pose.attributes[size_t(p[2])] * f[0];
    s.world[size_t(p[1])] = m;
}

}  // namespace

TEST(CustomStep, RunsItsFunctionOverItsParameters) {
    Rig rig;
    RigBuilder b(rig);
    b.begin_module("C_test", "test", Side::Center);
    ControlSpec spec;
    spec.name = "C_a_ctrl";
    spec.translate = true;
    const int c = b.add_control("C_test", Side::Center, -1, frame_at(glm::mat4(1.0f), {1, 2, 3}), spec);
    const int amount = b.add_attribute(c, "amount", AttributeUnit::Distance, -10, 10, 0);
    b.fk(b.node_of_control(c));
    const int out = b.add_node("C_out_mch", -1, Layer::Mch, glm::mat4(1.0f));
    const int ints[3] = {b.node_of_control(c), out, amount};
    const float floats[1] = {0.5f};
    b.add_custom_step(lift, StepReport::Solver, ints, floats);
    ASSERT_EQ(rig.steps.size(), 2u);
    const auto* st = std::get_if<CustomStep>(&rig.steps[1]);
    ASSERT_NE(st, nullptr);
    EXPECT_EQ(st->report, StepReport::Solver);
    EXPECT_EQ(st->int_count, 3);
    EXPECT_EQ(st->float_count, 1);
    EXPECT_EQ(step_bit(rig.steps[1]), step_bit<CustomStep>());

    const Rig copy = rig;  // the function pointer and the parameters travel with the rig
    RigPose pose = rest_pose(copy);
    pose.channels[0].translate = {0.25f, 0.0f, 0.0f};
    pose.attributes[size_t(amount)] = 4.0f;
    RigState state;
    state.resize(copy);
    evaluate(copy, pose, state);
    EXPECT_EQ(glm::vec3(state.world[size_t(out)][3]), glm::vec3(1.25f, 4.0f, 3.0f));  // 2 + 4 * 0.5
}
