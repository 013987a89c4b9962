// Fingers from the hand's sections. The hand's direction is the mean offset from the wrist of
// the mesh's surface ahead of it (area-weighted; near the forearm's line, then near that mean's
// line); the hand's triangles, in a frame with x along that direction, are cut by planes
// x = v, one every 1/kHandSections of the template's hand length, keeping the pieces near the
// hand's running centre. Read from the hand's end back to the wrist, a piece continues the track of the one
// piece of the previous section its box overlaps; a piece overlapping several is where those
// tracks (fingers) join the palm. A track that starts at a tip and ends by joining is a finger:
// its pieces' centres are its centre line.
#include "core/fit/fit_hand.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

const char* const kFingerNames[5] = {"thumb", "index", "middle", "ring", "pinky"};

// L_NAME1..3_wdg and L_NAMETip_wdg, or nothing when the set lacks one of them.
std::vector<std::string> finger_chain(const FitTarget& t, const std::string& finger) {
    std::vector<std::string> chain;
    for (const char* k : {"1", "2", "3", "Tip"}) {
        const std::string name = "L_" + finger + k + "_wdg";
        if (!t.has(name)) return {};
        chain.push_back(name);
    }
    return chain;
}

// The hand's frame: origin at the wrist, x along the hand, y across it towards the index, z
// out of the palm.
struct HandFrame {
    glm::vec3 origin{0.0f}, x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f}, z{0.0f, 0.0f, 1.0f};
    glm::vec3 local(const glm::vec3& p) const {
        const glm::vec3 d = p - origin;
        return {glm::dot(d, x), glm::dot(d, y), glm::dot(d, z)};
    }
    glm::vec3 world(const glm::vec3& q) const { return origin + q.x * x + q.y * y + q.z * z; }
};

// Within the search region ahead of the wrist: at most kHandSearchLengths hands along `dir`,
// kHandRadius hands from its line; `margin` behind the wrist.
bool in_region(const glm::vec3& d, const glm::vec3& dir, float hand, float margin) {
    const float along = glm::dot(d, dir);
    return along >= -margin && along <= kHandSearchLengths * hand && glm::length(d - along * dir) <= kHandRadius * hand;
}

glm::vec3 hand_direction(const MeshSlicer& s, const glm::vec3& wrist, glm::vec3 dir, float hand) {
    const auto& p = s.positions();
    for (int pass = 0; pass < 2; ++pass) {
        glm::vec3 sum(0.0f);  // area-weighted offsets of the triangles' centroids: the surface's mean
        for (const auto& tri : s.triangles()) {
            if (!std::all_of(tri.begin(), tri.end(), [&](uint32_t v) { return in_region(p[v] - wrist, dir, hand, kWristMargin * hand); })) continue;
            const float area = glm::length(glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]));
            sum += area * ((p[tri[0]] + p[tri[1]] + p[tri[2]]) / 3.0f - wrist);
        }
        if (!(glm::length(sum) > 0.0f)) break;
        dir = glm::normalize(sum);
    }
    return dir;
}

HandFrame hand_frame(const glm::vec3& wrist, const glm::vec3& dir, const glm::vec3& across) {
    HandFrame f;
    f.origin = wrist;
    f.x = dir;
    glm::vec3 y = across - glm::dot(across, dir) * dir;
    if (!(glm::length(y) > 1e-6f * glm::length(across))) y = glm::cross(dir, std::abs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    f.y = glm::normalize(y);
    f.z = glm::cross(f.x, f.y);
    return f;
}

// The boxes of two pieces of parallel sections overlap in the plane (within `tol`).
bool overlap(const SliceCluster& p, const SliceCluster& q, float tol) {
    for (int j = 1; j < 3; ++j)
        if (p.lo[j] > q.hi[j] + tol || q.lo[j] > p.hi[j] + tol) return false;
    return true;
}

struct HandSections {
    HandFrame frame;
    float step = 0.0f;
    std::vector<std::vector<SliceCluster>> pieces;  // per section from the wrist outwards, largest first, in the frame
};

// The hand's triangles in its frame.
Mesh hand_mesh(const MeshSlicer& s, const HandFrame& f, float hand, float margin) {
    Mesh m;
    std::vector<int> index(s.positions().size(), -1);
    for (const auto& tri : s.triangles()) {
        if (!std::all_of(tri.begin(), tri.end(), [&](uint32_t v) { return in_region(s.positions()[v] - f.origin, f.x, hand, margin); }))
            continue;
        for (uint32_t v : tri) {
            if (index[v] < 0) {
                index[v] = static_cast<int>(m.positions.size());
                m.positions.push_back(f.local(s.positions()[v]));
            }
            m.indices.push_back(static_cast<uint32_t>(index[v]));
        }
    }
    return m;
}

// The hand's sections from the wrist until none is left near the running centre (the mean of
// the previous section's pieces).
HandSections section_hand(const MeshSlicer& s, const HandFrame& frame, float hand, float link) {
    HandSections h;
    h.frame = frame;
    h.step = hand / kHandSections;
    // Triangles from a little behind the wrist, so that the first sections cut a closed surface.
    const Mesh m = hand_mesh(s, frame, hand, kWristMargin * hand);
    if (m.indices.empty()) return h;
    const MeshSlicer local(m);
    glm::vec3 centre(0.0f);
    const float radius = kHandRadius * hand;
    for (int i = 0; i < static_cast<int>(kHandSearchLengths * kHandSections); ++i) {
        std::vector<SliceCluster> near;
        glm::vec3 sum(0.0f);
        float weight = 0.0f;
        for (const SliceCluster& c : local.slice(0, (static_cast<float>(i) + 0.5f) * h.step, link)) {
            const glm::vec3 size = c.size();
            if (glm::length(glm::vec2(c.centre.y - centre.y, c.centre.z - centre.z)) > radius || std::max(size.y, size.z) > 2.0f * radius)
                continue;
            near.push_back(c);
            sum += c.length * c.centre;
            weight += c.length;
        }
        if (near.empty() || !(weight > 0.0f)) break;
        centre = sum / weight;
        h.pieces.push_back(std::move(near));
    }
    return h;
}

struct Track {
    std::vector<SliceCluster> pieces;  // from its tip towards the wrist
    bool from_tip = true;              // started at a piece that continued nothing (a tip)
    bool joined = false;               // ended in a piece that joins it to other tracks (the palm)
};

// Tracks from the hand's end back to the wrist (see the file comment).
std::vector<Track> link_sections(const HandSections& h, float tol) {
    std::vector<Track> tracks;
    std::vector<int> active;
    for (size_t i = h.pieces.size(); i-- > 0;) {
        std::vector<int> next;
        std::vector<bool> taken(tracks.size(), false);
        for (const SliceCluster& p : h.pieces[i]) {
            std::vector<int> hits;
            for (int k : active)
                if (overlap(tracks[k].pieces.back(), p, tol)) hits.push_back(k);
            if (hits.size() == 1 && !taken[hits[0]]) {
                taken[hits[0]] = true;
                tracks[hits[0]].pieces.push_back(p);
                next.push_back(hits[0]);
                continue;
            }
            for (int k : hits)
                if (!taken[k]) tracks[k].joined = taken[k] = true;
            Track born;
            born.from_tip = hits.empty();
            born.pieces.push_back(p);
            tracks.push_back(std::move(born));
            taken.push_back(true);
            next.push_back(static_cast<int>(tracks.size()) - 1);
        }
        active = std::move(next);
    }
    return tracks;
}

// A finger's centre line from its base (where it joins the palm) to its end, half a section
// past its last piece, in the world.
std::vector<glm::vec3> centre_line(const Track& f, const HandSections& h) {
    std::vector<glm::vec3> line;
    for (size_t i = f.pieces.size(); i-- > 0;) line.push_back(h.frame.world(f.pieces[i].centre));
    line.push_back(h.frame.world(f.pieces.front().centre + glm::vec3(0.5f * h.step, 0.0f, 0.0f)));
    return line;
}

// A finger's line extended back into the palm to its knuckle: to `x` (in the frame), along the
// line through its base and its middle section's centre (its first sections, cut where it
// leaves the palm, can be off its line); nothing added
// when its base is no further out than `x`.
std::vector<glm::vec3> with_knuckle(const Track& f, const HandSections& h, float x) {
    std::vector<glm::vec3> line = centre_line(f, h);
    const glm::vec3 base = f.pieces.back().centre;
    if (!(base.x > x)) return line;
    const glm::vec3 ahead = f.pieces[f.pieces.size() / 2].centre;
    const float run = ahead.x - base.x;
    const glm::vec3 back = run > 0.0f ? base + (base - ahead) * ((base.x - x) / run) : glm::vec3(x, base.y, base.z);
    line.insert(line.begin(), h.frame.world(back));
    return line;
}

// How far from the wrist a finger leaves the palm.
float base_distance(const Track& f) { return f.pieces.back().centre.x; }

// A widget's distance from the wrist along the template's hand, as a fraction of it (0..1).
float hand_fraction(const FitTarget& t, const std::string& name) {
    const glm::vec3 w = t.template_at("L_wrist_wdg"), d = t.template_at("L_middleTip_wdg") - w;
    const float len2 = glm::dot(d, d);
    return len2 > 0.0f ? std::clamp(glm::dot(t.template_at(name) - w, d) / len2, 0.0f, 1.0f) : 0.0f;
}

// The hand's main piece (the largest) in the section at `fraction` of the hand's length.
const SliceCluster& section_at(const HandSections& h, float fraction) {
    const size_t n = h.pieces.size();
    return h.pieces[std::min(n - 1, static_cast<size_t>(std::clamp(fraction, 0.0f, 1.0f) * static_cast<float>(n)))].front();
}

// The four finger chains spread evenly across the hand (the frame's y, towards the index), at
// fractions 1/8, 3/8, 5/8, 7/8 of its width, or of the template's knuckle spacing (its
// index-to-pinky span, `span`, as 3/4 of it) where the hand is wider; the spread is centred on
// the carried chains' middle, moved only as far as needed to lie within the section (a fused
// thumb widens a mitten's section to one side). Each widget is in the section at its template
// distance; out of the palm (z) it keeps its carried offset within kSpreadInset of the
// section's thickness, so that the chains keep the template's curl (a straight finger leaves
// the build guessing its bend).
void spread_fingers(FitTarget& t, const HandSections& h, const std::vector<std::vector<std::string>>& chains, float span) {
    std::vector<std::vector<glm::vec3>> carried(chains.size());
    for (size_t k = 1; k < chains.size(); ++k)
        for (const std::string& name : chains[k]) carried[k].push_back(h.frame.local(t.at(name)));
    for (size_t j = 0; j < chains[1].size(); ++j) {
        float middle = 0.0f;
        for (size_t k = 1; k < chains.size(); ++k) middle += carried[k][j].y / static_cast<float>(chains.size() - 1);
        for (size_t k = 1; k < chains.size(); ++k) {
            const std::string& name = chains[k][j];
            const SliceCluster& c = section_at(h, hand_fraction(t, name));
            const float width = span > 0.0f ? std::min(c.size().y, span / 0.75f) : c.size().y;
            const float centre = std::clamp(middle, c.lo.y + 0.5f * width, c.hi.y - 0.5f * width);
            glm::vec3 p = c.centre;
            p.y = centre + (0.5f - (static_cast<float>(k) - 0.5f) / 4.0f) * width;
            const float half = kSpreadInset * c.size().z;
            p.z = std::clamp(carried[k][j].z, c.centre.z - half, c.centre.z + half);
            t.put(name, h.frame.world(p), kConfidenceTemplate);
        }
    }
}

}  // namespace

HandFit fit_hand(FitTarget& t, const MeshSlicer& s, float link) {
    HandFit fit;
    std::vector<std::vector<std::string>> chains;
    for (const char* f : kFingerNames) chains.push_back(finger_chain(t, f));
    if (!t.has("L_elbow_wdg") || !t.has("L_wrist_wdg") || std::any_of(chains.begin(), chains.end(), [](const auto& c) { return c.empty(); }))
        return fit;
    const glm::vec3 wrist = t.at("L_wrist_wdg"), forearm = wrist - t.at("L_elbow_wdg");
    const float hand = glm::length(t.at("L_middleTip_wdg") - wrist);
    if (!(glm::length(forearm) > 0.0f) || !(hand > 0.0f)) return fit;
    const glm::vec3 dir = hand_direction(s, wrist, glm::normalize(forearm), hand);
    const HandSections h = section_hand(s, hand_frame(wrist, dir, t.at("L_index1_wdg") - t.at("L_pinky1_wdg")), hand, link);
    if (h.pieces.size() < 4) return fit;
    fit.found = true;
    fit.length = static_cast<float>(h.pieces.size()) * h.step;

    std::vector<Track> fingers;
    for (Track& tr : link_sections(h, link))
        if (tr.from_tip && tr.joined && polyline_length(centre_line(tr, h)) >= kFingerMinFraction * fit.length)
            fingers.push_back(std::move(tr));
    // Across the hand from the index's side: five or more, the first is the thumb; fewer than
    // four, one leaving the palm on the index's side in the hand's first half is a mitten's thumb.
    std::sort(fingers.begin(), fingers.end(), [](const Track& x, const Track& y) { return x.pieces.back().centre.y > y.pieces.back().centre.y; });
    const bool separate = fingers.size() >= 4;
    const bool thumb = fingers.size() >= 5 || (!separate && !fingers.empty() && fingers[0].pieces.back().centre.y > 0.0f &&
                                               base_distance(fingers[0]) < 0.5f * fit.length);
    if (thumb) {
        std::vector<glm::vec3> line = centre_line(fingers[0], h);
        line.insert(line.begin(), glm::mix(wrist, line.front(), kThumbRootFraction));
        put_chain(t, chains[0], line, kConfidenceMeasured);
        fit.thumb = true;
    }  // else the thumb stays as carried onto the arm (pull_inside brings it in if need be)
    if (!separate) {
        fit.mitten = true;
        spread_fingers(t, h, chains, h.frame.local(t.at("L_index1_wdg")).y - h.frame.local(t.at("L_pinky1_wdg")).y);
        return fit;
    }
    // The four longest of the others, in order across the hand.
    std::vector<Track> four(fingers.begin() + (thumb ? 1 : 0), fingers.end());
    std::stable_sort(four.begin(), four.end(), [](const Track& x, const Track& y) { return x.pieces.size() > y.pieces.size(); });
    four.resize(4);
    std::sort(four.begin(), four.end(), [](const Track& x, const Track& y) { return x.pieces.back().centre.y > y.pieces.back().centre.y; });
    // The knuckles at the template's proportion of the hand's measured length (the fingers
    // leave the palm, at their webs, further out than their joints with it).
    for (size_t k = 0; k < 4; ++k)
        put_chain(t, chains[k + 1], with_knuckle(four[k], h, hand_fraction(t, chains[k + 1].front()) * fit.length), kConfidenceMeasured);
    fit.fingers = 4;
    return fit;
}

}  // namespace rs
