#include "core/rig/rig_builder.h"

namespace rs {

int RigBuilder::add_node(const std::string& name, int parent, Layer layer, const glm::mat4& rest) {
    RigNode n;
    n.name = name;
    n.parent = parent;
    n.layer = layer;
    n.rest = rest;
    n.offset = parent >= 0 ? glm::inverse(rig_.nodes[parent].rest) * rest : rest;
    rig_.nodes.push_back(n);
    return int(rig_.nodes.size()) - 1;
}

int RigBuilder::add_control(const std::string& module, Side side, int parent, const glm::mat4& rest, const ControlSpec& spec) {
    const int node = add_node(spec.name, parent, Layer::Ctrl, rest);
    RigControl c;
    c.name = spec.name;
    c.module = module;
    c.kind = spec.kind;
    c.shape = spec.shape;
    c.side = side;
    c.node = node;
    c.order = spec.order;
    c.size = spec.size;
    c.translate = spec.translate;
    c.rotate = spec.rotate;
    c.pick_parent = spec.pick_parent;
    rig_.controls.push_back(c);
    const int index = int(rig_.controls.size()) - 1;
    rig_.nodes[node].control = index;
    if (!rig_.modules.empty() && rig_.modules.back().name == module) rig_.modules.back().controls.push_back(index);
    return index;
}

int RigBuilder::add_attribute(int control, const std::string& name, AttributeUnit unit, float min, float max,
                              float default_value, std::vector<std::string> choices) {
    RigAttribute a{name, unit, min, max, default_value, std::move(choices), control};
    rig_.attributes.push_back(a);
    const int index = int(rig_.attributes.size()) - 1;
    rig_.controls[control].attributes.push_back(index);
    return index;
}

void RigBuilder::add_custom_step(CustomStepFn run, StepReport report, std::span<const int> ints, std::span<const float> floats) {
    CustomStep st;
    st.run = run;
    st.report = report;
    st.ints = int(rig_.step_ints.size());
    st.int_count = int(ints.size());
    st.floats = int(rig_.step_floats.size());
    st.float_count = int(floats.size());
    rig_.step_ints.insert(rig_.step_ints.end(), ints.begin(), ints.end());
    rig_.step_floats.insert(rig_.step_floats.end(), floats.begin(), floats.end());
    add_step(st);
}

RigModule& RigBuilder::begin_module(const std::string& name, const std::string& type, Side side) {
    rig_.modules.push_back({name, type, side, {}, {}});
    return rig_.modules.back();
}

glm::mat4 frame_at(const glm::mat4& frame, const glm::vec3& p) {
    glm::mat4 m = frame;
    m[3] = glm::vec4(p, 1.0f);
    return m;
}

}  // namespace rs
