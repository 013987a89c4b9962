#include "core/rig/skeleton.h"

#include "core/base/names.h"
#include "core/rig/module_registry.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

const glm::mat3 kMirror(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));  // negates X

struct JointInfo {
    int widget = -1;
    int parent = -1;  // joint index
    int chain_child = -1;
    std::vector<int> children;
};

// The child that continues the chain: same module first, then same side, then the one
// nearest the children's centre (the wrist aims at the middle finger, the chest at the neck).
int pick_chain_child(const std::vector<JointInfo>& joints, const WidgetSet& set, int j) {
    const auto& kids = joints[j].children;
    if (kids.empty()) return -1;
    const WidgetDef& me = set.widgets[joints[j].widget].def;
    auto def = [&](int k) -> const WidgetDef& { return set.widgets[joints[k].widget].def; };
    for (int k : kids)
        if (def(k).module == me.module) return k;
    std::vector<int> pool;
    for (int k : kids)
        if (def(k).side == me.side) pool.push_back(k);
    if (pool.empty()) pool = kids;
    glm::vec3 mean(0.0f);
    for (int k : pool) mean += set.widgets[joints[k].widget].position;
    mean /= float(pool.size());
    return *std::min_element(pool.begin(), pool.end(), [&](int a, int b) {
        return glm::length(set.widgets[joints[a].widget].position - mean) < glm::length(set.widgets[joints[b].widget].position - mean);
    });
}

bool is_generic_side_joint(const std::string& widget_name) {
    const auto parts = parse_name(widget_name);
    const std::string part = parts ? parts->part : widget_name;
    return part.find("clavicle") != std::string::npos || part.find("scapula") != std::string::npos;
}

// Unit vector `v` made perpendicular to unit `x`; empty (zero) when nearly parallel.
glm::vec3 perpendicular(const glm::vec3& v, const glm::vec3& x) {
    const glm::vec3 p = v - glm::dot(v, x) * x;
    const float len = glm::length(p);
    return len > 1e-4f * std::max(glm::length(v), 1e-12f) ? p / len : glm::vec3(0.0f);
}

// The pole side of the bend at m in the chain a-m-e: from the line a-e towards m.
glm::vec3 bend_vector(const glm::vec3& a, const glm::vec3& m, const glm::vec3& e) {
    const glm::vec3 ae = e - a;
    const float len2 = glm::dot(ae, ae);
    if (len2 <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 closest = a + ae * (glm::dot(m - a, ae) / len2);
    const glm::vec3 b = m - closest;
    // Below ~0.6 degrees of bend the direction is noise: treat the limb as straight.
    return glm::length(b) > 0.01f * std::sqrt(len2) ? glm::normalize(b) : glm::vec3(0.0f);
}

glm::mat3 frame_from_xy(const glm::vec3& x, const glm::vec3& y) { return glm::mat3(x, y, glm::cross(x, y)); }

struct Orienter {
    const WidgetSet& set;
    const WidgetSet* defaults;
    const std::vector<JointInfo>& joints;
    std::vector<std::string>& notes;

    // Positions seen from the left: right-side joints are oriented as their mirror image and
    // then reflected back, so both sides get the behaviour-mirrored frames exactly.
    glm::vec3 pos(int j, bool mirrored) const {
        const glm::vec3 p = set.widgets[joints[j].widget].position;
        return mirrored ? kMirror * p : p;
    }
    const WidgetDef& def(int j) const { return set.widgets[joints[j].widget].def; }

    bool same_module(int a, int b) const { return a >= 0 && b >= 0 && def(a).module == def(b).module; }

    // The limb triple (a, m, e) whose plane orients joint j, or false.
    bool limb_triple(int j, int& a, int& m, int& e) const {
        const int p = joints[j].parent, c = joints[j].chain_child;
        if (c < 0) return false;
        // A girdle (clavicle, scapula) is not part of the limb's plane: the shoulder takes the
        // plane of shoulder, elbow and wrist, as the IK solver does.
        if (same_module(p, j) && !is_generic_side_joint(def(p).name)) { a = p; m = j; e = c; return true; }
        const int cc = joints[c].chain_child;
        if (same_module(c, j) && same_module(cc, j)) { a = j; m = c; e = cc; return true; }
        return false;
    }

    // Y of a limb joint: towards the fold, perpendicular to its bone x. The upper joint of the
    // triple a-m-e folds towards the side its lower bone runs to, the mid joint towards the
    // side of a; the IK solver's frames (evaluate.cpp) use the same rule. (Projecting the
    // mid's offset from the line a-e instead flips once the angle at a or at e passes 90
    // degrees.) A straight limb takes the template's bend, else the module's pole direction.
    glm::vec3 fold_side(int j, bool mirrored, const glm::vec3& x) const {
        int a, m, e;
        if (limb_triple(j, a, m, e)) {
            const glm::vec3 f = fold_of(j == a, pos(a, mirrored), pos(m, mirrored), pos(e, mirrored), x);
            if (f != glm::vec3(0.0f)) return f;
            if (defaults) {
                const int da = defaults->find(def(a).name), dm = defaults->find(def(m).name), de = defaults->find(def(e).name);
                if (da >= 0 && dm >= 0 && de >= 0) {
                    auto dp = [&](int i) { return mirrored ? kMirror * defaults->widgets[i].position : defaults->widgets[i].position; };
                    const glm::vec3 df = fold_of(j == a, dp(da), dp(dm), dp(de), x);
                    if (df != glm::vec3(0.0f)) {
                        note_straight(m, "the template's bend direction");
                        return df;
                    }
                }
            }
            note_straight(m, "the default bend direction for a " + def(j).type);
        }
        const glm::vec3 hint = perpendicular(find_module_type(def(j).type).traits.pole_direction, x);
        return hint != glm::vec3(0.0f) ? -hint : -perpendicular(glm::vec3(0, 1, 0), x);
    }

    // The fold side for the upper (a) or mid (m) joint of a-m-e; zero when a-m-e is straight.
    static glm::vec3 fold_of(bool upper, const glm::vec3& a, const glm::vec3& m, const glm::vec3& e, const glm::vec3& x) {
        if (bend_vector(a, m, e) == glm::vec3(0.0f)) return glm::vec3(0.0f);
        return perpendicular(upper ? e - m : a - m, x);
    }

    void note_straight(int m, const std::string& what) const {
        const std::string note = "limb at '" + def(m).name + "' is too straight to tell its bend; used " + what;
        if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
    }

    glm::mat3 left_frame(int j, bool mirrored, const glm::vec3& x) const {
        if (def(j).side == Side::Center) {
            // Z towards the character's left; Y = Z x X.
            glm::vec3 z = perpendicular(glm::vec3(1, 0, 0), x);
            if (z == glm::vec3(0.0f)) z = glm::normalize(glm::cross(x, glm::vec3(0, 0, 1)));
            return glm::mat3(x, glm::cross(z, x), z);
        }
        if (find_module_type(def(j).type).traits.limb_like && !is_generic_side_joint(def(j).name))
            return frame_from_xy(x, fold_side(j, mirrored, x));
        glm::vec3 y = perpendicular(glm::vec3(0, 0, 1), x);  // generic: Y forward, else up
        if (y == glm::vec3(0.0f)) y = perpendicular(glm::vec3(0, 1, 0), x);
        return frame_from_xy(x, y);
    }

    glm::mat3 orient(int j) const {
        const bool right = def(j).side == Side::Right;
        const int c = joints[j].chain_child;
        const glm::vec3 x = glm::normalize(pos(c, right) - pos(j, right));
        const glm::mat3 f = left_frame(j, right, x);
        // Behaviour mirror: reflect, then negate every axis (keeps the frame right-handed).
        return right ? -(kMirror * f) : f;
    }
};

}  // namespace

int Skeleton::find(const std::string& name) const {
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return int(i);
    return -1;
}

Skeleton build_skeleton(const WidgetSet& set, const WidgetSet* defaults) {
    Skeleton skel;
    std::vector<JointInfo> info;
    std::vector<int> joint_of(set.size(), -1);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Widget& w : set.widgets) {
        lo = glm::min(lo, w.position);
        hi = glm::max(hi, w.position);
    }
    const float scale = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-6f});

    for (size_t i = 0; i < set.size(); ++i) {
        const Widget& w = set.widgets[i];
        int parent_widget = set.find(w.def.parent);
        while (parent_widget >= 0 && set.widgets[parent_widget].def.pivot_only)
            parent_widget = set.find(set.widgets[parent_widget].def.parent);
        if (w.def.pivot_only) {
            skel.pivots.push_back({w.def.name, w.def.module, w.position});
            continue;
        }
        JointInfo j;
        j.widget = int(i);
        j.parent = parent_widget >= 0 ? joint_of[parent_widget] : -1;
        if (j.parent >= 0) {
            const Widget& p = set.widgets[info[j.parent].widget];
            if (glm::length(w.position - p.position) < 1e-4f * scale)
                throw BuildError("zero-length bone: widget '" + w.def.name + "' sits on its parent '" + p.def.name +
                                 "'; move one of them apart");
            info[j.parent].children.push_back(int(info.size()));
        }
        joint_of[i] = int(info.size());
        info.push_back(j);
    }
    for (size_t j = 0; j < info.size(); ++j) info[j].chain_child = pick_chain_child(info, set, int(j));

    const Orienter orienter{set, defaults, info, skel.notes};
    for (size_t j = 0; j < info.size(); ++j) {
        const Widget& w = set.widgets[info[j].widget];
        Joint joint;
        joint.name = with_kind(w.def.name, NodeKind::Joint);
        joint.widget = w.def.name;
        joint.module = w.def.module;
        joint.type = w.def.type;
        joint.side = w.def.side;
        joint.parent = info[j].parent;
        glm::mat3 r(1.0f);
        if (info[j].chain_child >= 0) r = orienter.orient(int(j));
        else if (joint.parent >= 0) r = glm::mat3(skel.joints[joint.parent].rest);  // a tip keeps its parent's frame
        joint.deform = info[j].chain_child >= 0;  // a tip has no bone below it to deform
        joint.rest = glm::mat4(r);
        joint.rest[3] = glm::vec4(w.position, 1.0f);
        skel.joints.push_back(joint);
    }
    return skel;
}

}  // namespace rs
