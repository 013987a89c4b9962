#include "core/rig/rig.h"

#include <algorithm>

namespace rs {

RigPose rest_pose(const Rig& rig) {
    RigPose pose;
    pose.channels.assign(rig.controls.size(), ControlChannels{});
    pose.attributes.resize(rig.attributes.size());
    for (size_t i = 0; i < rig.attributes.size(); ++i) pose.attributes[i] = rig.attributes[i].default_value;
    return pose;
}

void RigState::resize(const Rig& rig) {
    world.assign(rig.nodes.size(), glm::mat4(1.0f));
    driven.assign(rig.nodes.size(), glm::vec3(0.0f));
}

glm::mat4 joint_world(const Rig& rig, const RigState& state, int joint) { return state.world[rig.deform_nodes[joint]]; }

int Rig::find_node(const std::string& name) const {
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == name) return int(i);
    return -1;
}

int Rig::find_control(const std::string& name) const {
    for (size_t i = 0; i < controls.size(); ++i)
        if (controls[i].name == name) return int(i);
    return -1;
}

int Rig::find_attribute(int control, const std::string& name) const {
    if (control < 0) return -1;
    for (int a : controls[control].attributes)
        if (attributes[a].name == name) return a;
    return -1;
}

const char* layer_name(Layer layer) {
    switch (layer) {
        case Layer::Org: return "ORG";
        case Layer::Mch: return "MCH";
        case Layer::Def: return "DEF";
        case Layer::Ctrl: return "CTRL";
    }
    return "";
}

const char* shape_name(ControlShape shape) {
    switch (shape) {
        case ControlShape::Circle: return "circle";
        case ControlShape::Box: return "box";
        case ControlShape::Diamond: return "diamond";
        case ControlShape::Arrows: return "arrows";
        case ControlShape::BodyOutline: return "body_outline";
        case ControlShape::Square: return "square";
        case ControlShape::Gear: return "gear";
    }
    return "";
}

}  // namespace rs
