// Building a rig in named stages, as Rigify's limb rigs do: nodes and controls are added with
// their rest world transforms (offsets are derived), then the evaluation steps are appended in
// dependency order. Modules use only this interface.
#pragma once
#include "core/rig/rig.h"

#include <span>
#include <string>

namespace rs {

struct ControlSpec {
    std::string name, kind;
    ControlShape shape = ControlShape::Circle;
    RotateOrder order = RotateOrder::XYZ;
    float size = 0.1f;
    bool translate = false, rotate = true;
    int pick_parent = -1;
};

class RigBuilder {
public:
    explicit RigBuilder(Rig& rig) : rig_(rig) {}

    // A node at `rest` (world) under `parent` (-1 for the world); its offset is derived.
    int add_node(const std::string& name, int parent, Layer layer, const glm::mat4& rest);
    // A control on a new CTRL node; its channels are zero at `rest`.
    int add_control(const std::string& module, Side side, int parent, const glm::mat4& rest, const ControlSpec& spec);
    int add_attribute(int control, const std::string& name, AttributeUnit unit, float min, float max, float default_value,
                      std::vector<std::string> choices = {});
    void add_step(const RigStep& step) { rig_.steps.push_back(step); }
    void fk(int node) { add_step(FkStep{node}); }
    // A custom step running `run` over copies of `ints` and `floats` (see CustomStep).
    void add_custom_step(CustomStepFn run, StepReport report, std::span<const int> ints, std::span<const float> floats);

    RigModule& begin_module(const std::string& name, const std::string& type, Side side);
    int node_of_control(int control) const { return rig_.controls[control].node; }
    Rig& rig() { return rig_; }

private:
    Rig& rig_;
};

// A rest frame with the rotation of `frame` at position `p`.
glm::mat4 frame_at(const glm::mat4& frame, const glm::vec3& p);

}  // namespace rs
