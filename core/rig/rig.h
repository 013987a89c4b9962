// The rig as data: a graph of transform nodes (Rigify's layers: ORG from the guides, MCH
// mechanism, DEF deforming the mesh, CTRL for the animator), controls with channels and custom
// attributes, and a flat program of steps (FK, IK solvers, blends, driven curves, spline IK,
// space switches) evaluated in one precomputed order. Evaluation reads and writes only the
// preallocated arrays in RigState: no allocation, no strings, no expressions (ozz-style jobs).
#pragma once
#include "core/rig/driven_curve.h"
#include "core/rig/rotation.h"
#include "core/rig/skeleton.h"

#include <array>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace rs {

enum class Layer { Org, Mch, Def, Ctrl };
const char* layer_name(Layer layer);

// Shape tells the purpose (DESIGN.md): circles rotate, boxes are IK ends, diamonds pole
// vectors, arrows translate, the big outline is the body, a gear carries switches.
enum class ControlShape { Circle, Box, Diamond, Arrows, BodyOutline, Square, Gear };
const char* shape_name(ControlShape shape);

// Units give every attribute a natural range: degrees (-180..180), percent (0..100), a toggle
// (0 off, 1 on), a choice (an index into names), or a distance in character heights.
enum class AttributeUnit { Degrees, Percent, Toggle, Choice, Distance };

struct RigNode {
    std::string name;
    int parent = -1;       // node index; parents come first
    Layer layer = Layer::Mch;
    glm::mat4 rest{1.0f};  // rest world transform
    glm::mat4 offset{1.0f};  // rest transform in the parent's space: the frozen group above a control
    int control = -1;      // the control whose channels move this node
};

struct RigAttribute {
    std::string name;  // "footRoll"
    AttributeUnit unit = AttributeUnit::Degrees;
    float min = -180.0f, max = 180.0f, default_value = 0.0f;
    std::vector<std::string> choices;  // for AttributeUnit::Choice
    int control = -1;
};

struct RigControl {
    std::string name;    // "L_armIk_ctrl"
    std::string module;  // "L_arm"
    std::string kind;    // root, body, fk, ik, pole, hips, chest, head, switch, pivot
    ControlShape shape = ControlShape::Circle;
    Side side = Side::Center;
    int node = -1;
    RotateOrder order = RotateOrder::XYZ;
    float size = 0.1f;   // drawing radius in metres
    bool translate = false, rotate = true;
    std::vector<int> attributes;  // indices into Rig::attributes
    int pick_parent = -1;         // pick-walk up
};

// What IK/FK matching needs of a limb, resolved at build time (no look-ups by name later).
struct LimbRoles {
    std::array<int, 4> joints{-1, -1, -1, -1};       // skeleton joints: upper, lower, end, ball
    std::array<int, 4> fk_controls{-1, -1, -1, -1};  // FK controls on those joints
    int ik_control = -1, pole_control = -1, settings_control = -1;
    int ik_target = -1;          // node the IK end follows (the IK control or the foot's target)
    int ikfk = -1, stretch = -1, lock = -1, toe_lift = -1;  // attributes
    glm::mat4 end_offset{1.0f};  // IK end's rest frame relative to the target's
};

struct RigModule {
    std::string name;  // "L_arm"
    std::string type;  // "arm"
    Side side = Side::Center;
    std::vector<int> controls;
    LimbRoles limb;    // for modules with IK (arm, leg, frontLeg and hindLeg)
    int first_step = 0, step_count = 0;  // the steps its build appended: Rig::steps[first, first + count)
    // An IK/FK limb (its LimbRoles are set). Not "limb-like": hands bend in a plane but have no IK.
    bool has_ik() const { return limb.ik_control >= 0; }
};

// ---- evaluation steps ----------------------------------------------------------------------
// world[node] = world[parent] * offset * channels(control) * driven[node]. With a pivot
// control, rotation happens about that control's translation (in the node's frame):
// T(t) * T(p) * R * T(-p), so the animator can move the pivot without moving the node.
struct FkStep { int node; int pivot = -1; };
// driven[node][axis] += curve(attribute) degrees. Rotations driven about one axis add up (they
// commute); the three sums then apply as one rotation after the channels, Y first, then X,
// then Z (spread and lean, then twist, then the bends: RotateOrder::YXZ).
struct DrivenStep { int node; int attribute; int axis; DrivenCurve curve; };
// Positions by the analytic rotate-plane solver; frames by aiming X along each bone with Y
// towards the fold (as the skeleton is oriented). The end takes the target's rotation.
struct TwoBoneIkStep {
    int start;        // node whose world position is the chain's root (the limb's parent joint space)
    int upper, lower, end;  // output MCH nodes (world matrices written)
    int target, pole; // control nodes
    int stretch = -1, lock = -1;  // attributes (toggle, percent), -1 for none
    float sign = 1.0f;            // -1 on the right side (behaviour-mirrored frames)
    glm::mat4 end_offset{1.0f};   // end's rest frame relative to the target control's rest frame
    // A hind leg's hock spring: as the chain folds (or straightens) at the mid joint from its
    // rest angle, the target turns about `spring_pivot`'s X axis (through its origin, the paw)
    // by spring% of that change, so the hock folds along with the stifle (Maya's spring solver
    // in spirit). spring_sign picks the way that carries the target away from the root.
    int spring = -1, spring_pivot = -1;  // attribute (percent), node; -1 for none
    float spring_sign = 1.0f;
    float spring_rest_angle = 0.0f;      // the mid joint's rest angle (radians), from the build
};
// world[out] = blend(world[a], world[b], attribute / 100)  (a at 0, b at 100)
struct BlendStep { int a, b, out; int attribute; };
// world[node] = world[source] * rest_delta (a child following another node's motion).
struct FollowStep { int node, source; glm::mat4 delta{1.0f}; };
// A twist joint between two nodes: its position is the lerp of theirs by `fraction`; its
// rotation is from's, turned about from's X (the bone) by that fraction of the twist `to` has
// gained relative to `from` since rest (rest_relation = inverse(rest from) * rest to).
struct TwistStep { int node, from, to; float fraction; glm::mat4 rest_relation{1.0f}; };
// A node's parent space chosen among targets by a choice attribute (index), or blended by a
// percent attribute between the first two. offsets[k] = inverse(rest(target k)) * rest(node),
// so every choice gives the node's rest at rest. With orient_only the position always comes
// from the first target (an arm's orient switch turns the shoulder, it does not move it).
struct SpaceStep {
    int node;
    std::array<int, 3> targets;
    std::array<glm::mat4, 3> offsets;
    int count;
    int attribute;
    bool blend = false;
    bool orient_only = false;
};
// Spline IK: joints distributed along a Bezier curve from `start` to `end` control frames.
struct SplineIkStep {
    int start, end;                 // control nodes (hips and chest, or neck base and head)
    std::array<int, 16> joints;     // output MCH nodes
    std::array<float, 16> lengths;  // rest segment lengths between consecutive joints
    int count;
    float rest_length;              // rest curve length C0
    int stretch = -1, twist = -1;   // attributes
    float tangent = 0.33f;          // handle length as a fraction of the chord
};

// A step whose behaviour a module supplies (core/rig/modules/NAME/NAME_steps.cpp): a plain
// function over the rig's flat parameter arrays, so new mechanisms (a tentacle's wave) need no
// change here. Its parameters are ranges of Rig::step_ints (nodes, attributes, counts) and
// Rig::step_floats (lengths, constants); it writes state.world of the nodes it owns. Like
// every step it allocates nothing and looks nothing up by name. `report` is the label the
// export report counts it by.
enum class StepReport { Solver, Constraint, DrivenCurve };
struct CustomStep;
struct Rig;
struct RigPose;
struct RigState;
using CustomStepFn = void (*)(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& state);
struct CustomStep {
    CustomStepFn run = nullptr;
    StepReport report = StepReport::Constraint;
    int ints = 0, int_count = 0;      // Rig::step_ints[ints, ints + int_count)
    int floats = 0, float_count = 0;  // Rig::step_floats[floats, floats + float_count)
};

using RigStep = std::variant<FkStep, DrivenStep, TwoBoneIkStep, BlendStep, FollowStep, TwistStep, SpaceStep, SplineIkStep,
                             CustomStep>;

// A step's kind as a bit (its place in RigStep), for the step kinds a module type declares.
constexpr unsigned step_bit(size_t variant_index) { return 1u << variant_index; }
template <class Step, class... Steps>
constexpr size_t step_index(const std::variant<Steps...>*) {
    size_t index = 0;
    bool found = false;
    ((found = found || std::is_same_v<Step, Steps>, index += found ? 0 : 1), ...);
    return index;
}
template <class Step>
constexpr unsigned step_bit() {
    return step_bit(step_index<Step>(static_cast<const RigStep*>(nullptr)));
}
inline unsigned step_bit(const RigStep& step) { return step_bit(step.index()); }

struct Rig {
    Skeleton skeleton;
    std::vector<RigNode> nodes;
    std::vector<RigControl> controls;
    std::vector<RigAttribute> attributes;
    std::vector<RigModule> modules;
    std::vector<RigStep> steps;          // the evaluation program, in order
    std::vector<int> step_ints;          // the custom steps' integer parameters (CustomStep::ints)
    std::vector<float> step_floats;      // and their numbers (CustomStep::floats)
    std::vector<int> deform_nodes;       // per skeleton joint: the node carrying its deformation
    float height = 1.0f;                 // character height (for relative tolerances)

    int find_node(const std::string& name) const;
    int find_control(const std::string& name) const;
    int find_attribute(int control, const std::string& name) const;
};

// ---- pose and evaluation --------------------------------------------------------------------
struct ControlChannels {
    glm::vec3 translate{0.0f};  // in the control's rest frame, metres
    glm::vec3 rotate{0.0f};     // degrees, in the control's rotation order
};

struct RigPose {
    std::vector<ControlChannels> channels;  // per control
    std::vector<float> attributes;          // per attribute
};

RigPose rest_pose(const Rig& rig);  // every control zero, attributes at their defaults

struct RigState {
    std::vector<glm::mat4> world;   // per node
    std::vector<glm::vec3> driven;  // per node: driven degrees about local X, Y, Z (scratch)
    void resize(const Rig& rig);
};

// A custom step's parameters.
inline std::span<const int> step_ints(const Rig& rig, const CustomStep& step) {
    return {rig.step_ints.data() + step.ints, size_t(step.int_count)};
}
inline std::span<const float> step_floats(const Rig& rig, const CustomStep& step) {
    return {rig.step_floats.data() + step.floats, size_t(step.float_count)};
}

// World matrices of the skeleton's joints after evaluation.
glm::mat4 joint_world(const Rig& rig, const RigState& state, int joint);

}  // namespace rs
