// Guide checks over the widget hierarchy.
//
// A bone runs from a joint widget to a joint child. A *chain* is a module's run of joints
// linked parent to child inside the module (clavicle, shoulder, elbow, wrist for L_arm); where
// a joint has several children in its module (a head with its head end and jaw) the chain goes
// on through the first in the template's order (the head end), which does not change while the
// user drags. Angles are between consecutive bones d1 = j - p and
// d2 = c - j: the bend atan2(|d1 x d2|, d1 . d2) is 0 for a straight line and 180 for a full
// fold, and the bend plane normal is d1 x d2.
//
// Limbs bend at a hinge, a fixed place along the chain per module type (ModuleTraits::
// hinge_index: the elbow after the clavicle and shoulder, the knee after the hip). The IK pole and the
// joint orientation come from the hinge's bend plane, so it must not be straight; the joints
// below it (ankle, ball, carpus, paw, hock) are hinges too for the straight check. Fingers bend
// as a whole (ModuleTraits::curls_as_whole): a finger is straight when its first and last bones
// are parallel.
#include "core/rig/guide_checks.h"

#include "core/base/names.h"
#include "core/rig/module_registry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {

namespace {

constexpr float kDegrees = 57.29577951f;

// Parents and chains by widget index, built per call (the set is small; positions change).
struct Links {
    std::vector<char> joint;                 // a finite, non-pivot widget
    std::vector<int> parent;                 // joint parent, -1 for a root or a pivot parent
    std::vector<int> prev;                   // the parent when it is in the same module, else -1
    std::vector<std::vector<int>> children;  // joint children in the same module
    std::vector<int> next;                   // the child continuing the chain (the first), or -1
    std::vector<char> leaf;                  // a joint without joint children: a tip or an end
};

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

const glm::vec3& pos(const WidgetSet& s, int i) { return s.widgets[i].position; }
const std::string& name(const WidgetSet& s, int i) { return s.widgets[i].def.name; }

float bend_degrees(const glm::vec3& d1, const glm::vec3& d2) {
    return std::atan2(glm::length(glm::cross(d1, d2)), glm::dot(d1, d2)) * kDegrees;
}

// "L_tag_elbow_wdg" -> "elbow", for messages.
std::string part_word(const std::string& widget) {
    const auto parts = parse_name(widget);
    const std::string part = parts ? parts->part : widget;
    return part.substr(part.rfind('_') + 1);
}

const ModuleTraits& traits(const WidgetSet& s, int i) { return find_module_type(s.widgets[i].def.type).traits; }

std::string fmt(const char* format, double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

Links make_links(const WidgetSet& s) {
    const int n = static_cast<int>(s.size());
    Links l{std::vector<char>(n), std::vector<int>(n, -1), std::vector<int>(n, -1), std::vector<std::vector<int>>(n),
            std::vector<int>(n, -1), std::vector<char>(n, 1)};
    for (int i = 0; i < n; ++i) l.joint[i] = !s.widgets[i].def.pivot_only && finite(pos(s, i));
    for (int i = 0; i < n; ++i) {
        const int p = s.widgets[i].def.parent.empty() ? -1 : s.find(s.widgets[i].def.parent);
        if (!l.joint[i] || p < 0 || !l.joint[p]) continue;
        l.parent[i] = p;
        l.leaf[p] = 0;
        if (s.widgets[p].def.module != s.widgets[i].def.module) continue;
        l.prev[i] = p;
        l.children[p].push_back(i);
    }
    for (int i = 0; i < n; ++i) l.next[i] = l.children[i].empty() ? -1 : l.children[i].front();
    return l;
}

// The chains of a module kind: from each joint that starts its module, along `next`.
std::vector<std::vector<int>> chains(const WidgetSet& s, const Links& l, bool (*want)(const ModuleTraits& traits)) {
    std::vector<std::vector<int>> out;
    for (int i = 0; i < static_cast<int>(s.size()); ++i) {
        if (!l.joint[i] || l.prev[i] >= 0 || !want(traits(s, i))) continue;
        std::vector<int> chain{i};
        while (l.next[chain.back()] >= 0) chain.push_back(l.next[chain.back()]);
        out.push_back(std::move(chain));
    }
    return out;
}

bool hinges_at_a_joint(const ModuleTraits& t) { return t.hinge_index >= 0; }
bool curls_as_whole(const ModuleTraits& t) { return t.curls_as_whole; }

struct Checker {
    const WidgetSet& s;
    const Links l;
    const float height;
    std::vector<GuideIssue> out;

    bool zero(int a, int b) const { return glm::length(pos(s, b) - pos(s, a)) < kZeroBoneFraction * height; }

    void add(int widget, const char* kind, std::string message, std::string fix,
             GuideSeverity severity = GuideSeverity::Warning) {
        out.push_back({name(s, widget), kind, severity, std::move(message), std::move(fix)});
    }

    void zero_length() {
        for (int i = 0; i < static_cast<int>(s.size()); ++i) {
            const int p = l.parent[i];
            if (p < 0 || !zero(p, i)) continue;
            add(i, "zero_length", name(s, i) + " sits on its parent " + name(s, p) + ": the bone between them has zero length",
                "drag " + name(s, i) + " off " + name(s, p) + " to the joint's centre", GuideSeverity::Error);
        }
    }

    // The bend at chain[k] between its neighbours in the chain, or -1 when a bone is zero.
    float bend_at(const std::vector<int>& chain, size_t k) const {
        const int p = chain[k - 1], j = chain[k], c = chain[k + 1];
        if (zero(p, j) || zero(j, c)) return -1.0f;
        return bend_degrees(pos(s, j) - pos(s, p), pos(s, c) - pos(s, j));
    }

    void straight_limbs() {
        for (const auto& chain : chains(s, l, hinges_at_a_joint)) {
            for (size_t k = size_t(traits(s, chain[0]).hinge_index); k + 1 < chain.size(); ++k) {
                const float a = bend_at(chain, k);
                if (a < 0.0f || a >= kStraightDegrees) continue;
                const int j = chain[k];
                add(j, "straight_limb",
                    name(s, j) + " is in line with " + name(s, chain[k - 1]) + " and " + name(s, chain[k + 1]) + " (bend " +
                        fmt("%.1f", a) + " degrees): the build will use the template's bend direction",
                    "bend the " + part_word(name(s, j)) + " (" + name(s, j) + ") slightly towards its natural bend");
            }
        }
    }

    // A finger's curl is the angle between its first and last bones.
    void straight_fingers() {
        for (const auto& chain : chains(s, l, curls_as_whole)) {
            if (chain.size() < 3) continue;
            const int a = chain[0], b = chain[1], y = chain[chain.size() - 2], z = chain.back();
            if (zero(a, b) || zero(y, z)) continue;
            const float curl = bend_degrees(pos(s, b) - pos(s, a), pos(s, z) - pos(s, y));
            if (curl >= kStraightDegrees) continue;
            add(b, "straight_limb",
                "the finger through " + name(s, b) + " (" + name(s, a) + " to " + name(s, z) + ") is straight (curl " +
                    fmt("%.1f", curl) + " degrees): the build will use the template's curl direction",
                "curl " + name(s, b) + " slightly towards the finger's natural bend");
        }
    }

    void folded_chains() {
        for (int j = 0; j < static_cast<int>(s.size()); ++j) {
            const int p = l.prev[j], c = l.next[j];
            if (p < 0 || c < 0 || zero(p, j) || zero(j, c)) continue;
            const float a = bend_degrees(pos(s, j) - pos(s, p), pos(s, c) - pos(s, j));
            if (a <= kFoldedDegrees) continue;
            add(j, "folded_chain",
                s.widgets[j].def.module + " folds back on itself at " + name(s, j) + ": " + name(s, p) + " -> " + name(s, j) +
                    " -> " + name(s, c) + " turns " + fmt("%.0f", a) + " degrees",
                "move " + name(s, c) + " on along the chain, away from " + name(s, p));
        }
    }

    // Bone j -> c against the mean of the bone into j and the bone out of c along the chain.
    void short_bones() {
        for (int j = 0; j < static_cast<int>(s.size()); ++j) {
            for (int c : l.children[j]) {
                if (zero(j, c)) continue;  // already an error
                float sum = 0.0f;
                int count = 0;
                if (l.prev[j] >= 0) sum += glm::length(pos(s, j) - pos(s, l.prev[j])), ++count;
                if (l.next[c] >= 0) sum += glm::length(pos(s, l.next[c]) - pos(s, c)), ++count;
                const float len = glm::length(pos(s, c) - pos(s, j));
                if (count == 0 || len >= kShortBoneFraction * sum / count) continue;
                add(c, "short_bone",
                    "the bone " + name(s, j) + " -> " + name(s, c) + " is " + fmt("%.0f", 100.0 * len * count / sum) +
                        "% as long as its neighbours in " + s.widgets[c].def.module,
                    "move " + name(s, c) + " and " + name(s, j) + " apart, to their joint centres");
            }
        }
    }

    // Not the root (on the ground) nor tips and ends (fingertips, toes, head end: on the skin).
    void outside(const InsideMesh& mesh) {
        for (int i = 0; i < static_cast<int>(s.size()); ++i) {
            if (l.parent[i] < 0 || l.leaf[i] || !mesh.outside_by_more_than(pos(s, i), kOutsideFraction * height)) continue;
            add(i, "outside_mesh", name(s, i) + " is outside the mesh",
                "move " + name(s, i) + " inside the body, to the joint's centre");
        }
    }
};

// A limb's hinge (elbow, knee, stifle) and its bend plane normal, when it bends.
struct Hinge {
    int joint, root, end;
    glm::vec3 normal;
};

// In widget order, so the issues come out in a stable order.
std::vector<Hinge> hinges(const WidgetSet& s, const Links& l, float height) {
    std::vector<Hinge> out;
    for (const auto& chain : chains(s, l, hinges_at_a_joint)) {
        const size_t k = size_t(traits(s, chain[0]).hinge_index);
        if (k + 1 >= chain.size()) continue;
        const glm::vec3 d1 = pos(s, chain[k]) - pos(s, chain[k - 1]), d2 = pos(s, chain[k + 1]) - pos(s, chain[k]);
        const float a = bend_degrees(d1, d2), zero = kZeroBoneFraction * height;
        if (glm::length(d1) < zero || glm::length(d2) < zero || a < kStraightDegrees || a > kFoldedDegrees) continue;
        out.push_back({chain[k], chain[k - 1], chain[k + 1], glm::cross(d1, d2)});
    }
    return out;
}

const Hinge* find_hinge(const WidgetSet& s, const std::vector<Hinge>& hs, const std::string& joint) {
    for (const Hinge& h : hs)
        if (name(s, h.joint) == joint) return &h;
    return nullptr;
}

// Mirroring negates X, and d1 x d2 of mirrored bones is -(M n): a bend normal's mirror image
// is (n.x, -n.y, -n.z).
glm::vec3 mirror_normal(const glm::vec3& n) { return glm::vec3(n.x, -n.y, -n.z); }

// Against the template where it has the joint; otherwise left against right.
void flipped_bends(Checker& c, const WidgetSet* defaults) {
    const std::vector<Hinge> now = hinges(c.s, c.l, c.height);
    const std::vector<Hinge> before = defaults ? hinges(*defaults, make_links(*defaults), c.height) : std::vector<Hinge>{};
    std::vector<char> judged(c.s.size(), 0);
    for (const Hinge& h : now) {
        const std::string& joint = name(c.s, h.joint);
        const Hinge* d = defaults ? find_hinge(*defaults, before, joint) : nullptr;
        if (!d) continue;
        judged[h.joint] = 1;
        if (glm::dot(h.normal, d->normal) >= 0.0f) continue;
        c.add(h.joint, "flipped_bend",
              joint + " bends the other way from the template's " + part_word(joint) + ": the limb would bend backwards",
              "move " + joint + " to the other side of the line from " + name(c.s, h.root) + " to " + name(c.s, h.end));
    }
    for (const Hinge& h : now) {
        if (c.s.widgets[h.joint].def.side != Side::Left) continue;
        const int m = c.s.mirror_of(h.joint);
        const Hinge* r = m < 0 ? nullptr : find_hinge(c.s, now, name(c.s, m));
        if (!r || (judged[h.joint] && judged[r->joint])) continue;
        if (glm::dot(mirror_normal(h.normal), r->normal) >= 0.0f) continue;
        c.add(h.joint, "flipped_bend",
              name(c.s, h.joint) + " and its mirror partner " + name(c.s, r->joint) +
                  " bend opposite ways: the two sides would bend differently",
              "move one of them to the other side of its limb's line, or mirror the side that is right");
    }
}

float character_height(const Bounds& b) {
    const glm::vec3 size = b.size();
    if (std::isfinite(size.y) && size.y > 0.0f) return size.y;
    const float m = std::max({size.x, size.y, size.z});
    return std::isfinite(m) && m > 0.0f ? m : 1.0f;
}

}  // namespace

const char* severity_name(GuideSeverity severity) { return severity == GuideSeverity::Error ? "error" : "warning"; }

GuideContext make_guide_context(const Mesh& mesh) { return GuideContext{InsideMesh(mesh)}; }

std::vector<GuideIssue> check_guides(const WidgetSet& widgets, const GuideContext* mesh, const Bounds& bounds,
                                     const WidgetSet* defaults) {
    Checker c{widgets, make_links(widgets), character_height(bounds), {}};
    c.zero_length();
    c.straight_limbs();
    c.straight_fingers();
    flipped_bends(c, defaults);
    if (mesh && !mesh->inside.empty()) c.outside(mesh->inside);
    c.folded_chains();
    c.short_bones();
    return std::move(c.out);
}

bool has_guide_errors(const std::vector<GuideIssue>& issues) {
    for (const GuideIssue& i : issues)
        if (i.severity == GuideSeverity::Error) return true;
    return false;
}

std::string format_guide_issue(const GuideIssue& issue) {
    return std::string(severity_name(issue.severity)) + ": " + issue.kind + ": " + issue.message + ". Fix: " + issue.fix;
}

}  // namespace rs
