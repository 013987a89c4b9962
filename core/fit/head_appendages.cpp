// Seeds: the longest piece on each side of the mirror plane in the section just under the top.
// A piece across the plane as long as those is a skull (the top is a head, with at most
// something small on it): no appendages. Each side is then followed down and ends where its
// piece reaches across the mirror plane, i.e. has merged with the skull.
#include "core/fit/head_appendages.h"

#include "core/widgets/widget_set.h"

#include <cmath>
#include <limits>

namespace rs {

namespace {

bool crosses(const SliceCluster& c) { return c.lo.x <= 0.0f && c.hi.x >= 0.0f; }

LimbTrack follow_down(const MeshSlicer& s, const SliceCluster& seed, float start, float step, float link, float sign) {
    TrackOptions o;
    o.axis = 1;
    o.start = start;
    o.step = -step;
    o.max_steps = static_cast<int>(0.5f * s.bounds().size().y / step);
    o.link = link;
    o.grow_limit = std::numeric_limits<float>::max();  // the merge with the skull is the stop below
    return track_limb(s, o, seed.centre, [&](const SliceCluster& c) { return sign > 0 ? c.lo.x <= 0.0f : c.hi.x >= 0.0f; });
}

}  // namespace

HeadAppendages find_head_appendages(const MeshSlicer& s, float step, float link) {
    HeadAppendages a;
    const float height = s.bounds().size().y;
    if (!(height > 0.0f) || !(step > 0.0f)) return a;
    const float start = s.bounds().max.y - 0.5f * step;
    const SliceCluster *l = nullptr, *r = nullptr, *centre = nullptr;
    const std::vector<SliceCluster> pieces = s.slice(1, start, link);
    for (const SliceCluster& c : pieces) {  // longest first
        if (crosses(c)) centre = centre ? centre : &c;
        else if (c.lo.x > 0.0f) l = l ? l : &c;
        else r = r ? r : &c;
    }
    if (!l || !r || (centre && centre->length >= std::min(l->length, r->length))) return a;
    // A pair, not two unrelated things: each near the other's mirror image.
    if (glm::length(l->centre - mirror_point(r->centre)) > 0.5f * std::max(l->centre.x, -r->centre.x)) return a;
    a.left = follow_down(s, *l, start, step, link, 1.0f);
    a.right = follow_down(s, *r, start, step, link, -1.0f);
    if (!a.left.joined || !a.right.joined || a.left.samples.empty() || a.right.samples.empty()) return a;
    a.base = std::max(a.left.samples.back().value, a.right.samples.back().value);
    a.found = s.bounds().max.y - a.base >= kAppendageMinFraction * height;
    return a;
}

}  // namespace rs
