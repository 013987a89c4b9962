// Legs: the pieces of a horizontal slice just above the ground, on each side of the mirror
// plane, followed upwards until they join the body. A piece that crosses the plane (a robe, a
// belly, a sphere) is not a foot.
#include "core/fit/body_parts.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

// Foot pieces on one side (sign +1 left, -1 right), front to back.
std::vector<SliceCluster> feet_on_side(const std::vector<SliceCluster>& pieces, float sign, float longest) {
    std::vector<SliceCluster> feet;
    for (const SliceCluster& c : pieces) {
        if (c.length < kFootPieceFraction * longest) continue;
        const float near_x = sign > 0 ? c.lo.x : -c.hi.x;  // the side nearest the mirror plane
        if (near_x <= 0.0f) continue;
        feet.push_back(c);
    }
    std::sort(feet.begin(), feet.end(), [](const SliceCluster& a, const SliceCluster& b) { return a.centre.z > b.centre.z; });
    return feet;
}

// Feet come in mirror pairs: a piece whose mirror image meets no piece of the other side (a
// tail tip curled onto the ground just off the plane) is not a foot. The mirror plane is found
// to a vertex's tolerance, so a tail lying on it falls to one side or the other as the mesh's
// last digits do: the Rat with its vertices moved 0.05% of its diagonal at random had its tail
// taken for a hind foot, and its fit skipped. Within `link` of touching counts. Where no piece
// of a side has a partner (a stride), both sides are kept as they were.
bool mirror_meets(const SliceCluster& a, const SliceCluster& b, float link) {
    return -b.hi.x <= a.hi.x + link && -b.lo.x >= a.lo.x - link && b.lo.z <= a.hi.z + link && b.hi.z >= a.lo.z - link;
}

void keep_mirrored(std::vector<SliceCluster>& left, std::vector<SliceCluster>& right, float link) {
    const auto partnered = [link](const std::vector<SliceCluster>& side, const std::vector<SliceCluster>& other) {
        std::vector<SliceCluster> out;
        for (const SliceCluster& c : side)
            if (std::any_of(other.begin(), other.end(), [&](const SliceCluster& o) { return mirror_meets(c, o, link); })) out.push_back(c);
        return out;
    };
    std::vector<SliceCluster> l = partnered(left, right), r = partnered(right, left);
    if (l.empty() || r.empty()) return;
    left = std::move(l), right = std::move(r);
}

LimbTrack track_leg(const MeshSlicer& slicer, const BodyParts& parts, const SliceCluster& foot, float sign,
                    const std::vector<SliceCluster>& others) {
    TrackOptions o;
    o.axis = 1;
    o.start = parts.ground + kFootSliceFraction * parts.height;
    o.step = parts.step;
    o.max_steps = static_cast<int>(0.9f / kLegStepFraction);
    o.link = parts.link;
    const auto stop = [&](const SliceCluster& c) {
        if ((sign > 0 ? c.lo.x : -c.hi.x) <= 0.0f) return true;  // reached the mirror plane
        for (const SliceCluster& f : others)  // joined another leg of the same side
            if (distance_to_section(c, f.centre, 1) <= 0.0f) return true;
        return false;
    };
    return track_limb(slicer, o, foot.centre, stop);
}

}  // namespace

BodyParts find_body_parts(const MeshSlicer& slicer) {
    BodyParts parts;
    const Bounds& b = slicer.bounds();
    parts.ground = b.min.y;
    parts.height = b.size().y;
    parts.link = kLinkFraction * slicer.diagonal();
    parts.step = kLegStepFraction * parts.height;
    if (!(parts.height > 0.0f) || !(b.size().x > 0.0f) || !(b.size().z > 0.0f)) {
        parts.why = "the mesh is flat or empty";
        return parts;
    }
    const std::vector<SliceCluster> pieces = slicer.slice(1, parts.ground + kFootSliceFraction * parts.height, parts.link);
    if (pieces.empty()) {
        parts.why = "nothing stands on the ground";
        return parts;
    }
    const float longest = pieces.front().length;
    std::vector<SliceCluster> left = feet_on_side(pieces, 1.0f, longest), right = feet_on_side(pieces, -1.0f, longest);
    keep_mirrored(left, right, parts.link);
    if (left.empty() || right.empty()) {
        parts.why = "no separate feet on both sides of the mirror plane";
        return parts;
    }
    const float length = b.size().z;
    const auto split = [&](const std::vector<SliceCluster>& f) {
        return f.size() >= 2 && f.front().centre.z - f.back().centre.z > kFrontHindSeparation * length;
    };
    const bool four = split(left) && split(right);
    std::vector<SliceCluster> lf, rf;
    if (four) {
        lf = {left.front(), left.back()};
        rf = {right.front(), right.back()};
    } else {
        // One foot a side: the biggest piece (a second piece is a toe or a prop touching down).
        const auto biggest = [](const std::vector<SliceCluster>& f) {
            return *std::max_element(f.begin(), f.end(), [](const SliceCluster& a, const SliceCluster& c) { return a.length < c.length; });
        };
        lf = {biggest(left)};
        rf = {biggest(right)};
    }
    for (size_t i = 0; i < lf.size(); ++i) {
        std::vector<SliceCluster> lo(lf), ro(rf);
        lo.erase(lo.begin() + static_cast<long>(i));
        ro.erase(ro.begin() + static_cast<long>(i));
        parts.left_legs.push_back(track_leg(slicer, parts, lf[i], 1.0f, lo));
        parts.right_legs.push_back(track_leg(slicer, parts, rf[i], -1.0f, ro));
    }
    parts.kind = four ? "quadruped" : "biped";
    const float hind_z = 0.5f * (lf.back().centre.z + rf.back().centre.z);
    parts.tail = hind_z - b.min.z > kTailReachFraction * parts.height;
    if (!four) parts.ears = find_head_appendages(slicer, parts.step, parts.link);
    return parts;
}

}  // namespace rs
