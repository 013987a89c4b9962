#include "core/skin/bone_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

namespace rs {

namespace {

struct Candidate {
    float ranked = 0.0f;    // distance with the normal bias, for ranking
    float distance = 0.0f;  // true distance (clamped up to min_distance)
    uint16_t bone = 0;
    glm::vec3 closest{0.0f};
    bool operator<(const Candidate& o) const { return ranked != o.ranked ? ranked < o.ranked : bone < o.bone; }
};

// The deform bones with their bounding spheres, for a quick lower bound on the distance.
struct BoneSet {
    std::vector<uint16_t> index;      // into the bone list
    std::vector<glm::vec3> centre;    // of the segment
    std::vector<float> radius;        // half its length
    explicit BoneSet(const std::vector<Bone>& bones) {
        for (size_t b = 0; b < bones.size(); ++b)
            if (bones[b].deform) {
                index.push_back(uint16_t(b));
                centre.push_back(0.5f * (bones[b].head + bones[b].tail));
                radius.push_back(0.5f * glm::length(bones[b].tail - bones[b].head));
            }
    }
};

// The kMaxTied deform bones nearest p (normal n) by biased distance, nearest first. The bias
// divides by at most 1 + 0.0005 b, so a bone whose distance (or its bounding sphere's) over
// that is beyond the last candidate kept is skipped without the exact computation.
void rank_bones(const glm::vec3& p, const glm::vec3& n, const std::vector<Bone>& bones, const BoneSet& set,
                const SourceOptions& o, std::vector<Candidate>& out) {
    out.clear();
    const float most = 1.0f / (1.0f + 0.0005f * o.normal_bias);
    for (size_t i = 0; i < set.index.size(); ++i) {
        const bool full = out.size() == VertexSources::kMaxTied;
        if (full && (glm::length(p - set.centre[i]) - set.radius[i]) * most > out.back().ranked) continue;
        const Bone& bone = bones[set.index[i]];
        const SegmentPoint s = point_segment_distance(p, bone.head, bone.tail);
        if (full && s.distance * most > out.back().ranked) continue;
        Candidate c{s.distance, std::max(s.distance, o.min_distance), set.index[i], s.closest};
        if (s.distance > 0.0f) {
            const float cosine = glm::dot((p - s.closest) / s.distance, n);
            c.ranked = s.distance / (1.0f - o.normal_bias + o.normal_bias * 0.5f * (cosine + 1.001f));
        }
        if (full) {
            if (!(c < out.back())) continue;
            out.pop_back();
        }
        out.insert(std::upper_bound(out.begin(), out.end(), c), c);
    }
}

// The candidates tied with the nearest (within 1 + tie of its rank) that pass `ok`.
template <class Ok>
VertexSources tied_sources(const std::vector<Candidate>& ranked, float tie, Ok ok) {
    VertexSources s;
    if (ranked.empty()) return s;
    const float limit = ranked[0].ranked * (1.0f + tie);
    for (size_t i = 0; i < ranked.size() && ranked[i].ranked <= limit; ++i)
        if (ok(ranked[i])) {
            if (s.count == 0) s.distance = ranked[i].distance;
            s.bones[s.count++] = ranked[i].bone;
        }
    return s;
}

// 2 * half directions spread over the sphere (a Fibonacci spiral), each with its mirror
// image in x, so a left and a right bone search mirrored directions.
std::vector<glm::vec3> mirrored_directions(int half) {
    std::vector<glm::vec3> d;
    for (int k = 0; k < half; ++k) {
        const float z = 1.0f - 2.0f * (float(k) + 0.5f) / float(half), r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const float phi = float(k) * 2.39996323f;  // the golden angle
        const glm::vec3 v(r * std::cos(phi), z, r * std::sin(phi));
        d.push_back(v), d.push_back({-v.x, v.y, v.z});
    }
    return d;
}

// Fraction of 21 evenly spaced points of the bone that are inside the mesh.
float inside_fraction(const Bone& b, const InsideMesh& inside) {
    int n = 0;
    for (int k = 0; k <= 20; ++k) n += inside.inside(b.head + (b.tail - b.head) * (float(k) / 20.0f));
    return float(n) / 21.0f;
}

// The re-aimed tail of a leaf bone (see the header); `parent` is the unit direction of the
// bone ending at its head, or zero; a `midline` bone (on the x = 0 mirror plane, as a spine,
// jaw or tail bone) searches only the directions in that plane.
glm::vec3 reaimed_tail(const Bone& b, const glm::vec3& parent, const TriangleBvh& surface, bool midline) {
    static const std::vector<glm::vec3> directions = mirrored_directions(400);
    const float len = glm::length(b.tail - b.head);
    const glm::vec3 original = (b.tail - b.head) / len;
    const float far = 4.0f * len;
    float best = -1.0f, best_run = 0.0f;
    glm::vec3 best_dir = original;
    for (glm::vec3 d : directions) {
        if (midline) {  // a bone on the mirror plane stays on it
            if (d.x > 0.0f || glm::length(glm::vec2(d.y, d.z)) < 1e-3f) continue;
            d = glm::normalize(glm::vec3(0.0f, d.y, d.z));
        }
        if (glm::dot(d, -parent) > 0.5f) continue;  // back along the parent
        const float run = surface.first_hit(b.head, b.head + far * d, 0.0f, 1.0f) * far;
        const float score = run * 0.5f * (1.0f + glm::dot(d, original));
        if (score > best) best = score, best_run = run, best_dir = d;
    }
    return b.head + best_dir * std::min(len, 0.9f * best_run);
}

// The leaf [head, tail] shortened to where it comes nearer another deform bone's head than
// its own head: on P = h + t (tail - h), |P - h_j| = |P - h| at t = |h_j - h|^2 / (2 D.(h_j - h)).
glm::vec3 stopped_at_heads(const Bone& b, const std::vector<Bone>& bones, float tol) {
    const glm::vec3 d = b.tail - b.head;
    float t = 1.0f;
    for (const Bone& o : bones) {
        const glm::vec3 e = o.head - b.head;
        const float along = glm::dot(d, e);
        if (!o.deform || glm::length(e) <= tol || along <= 0.0f) continue;  // itself and bones at its head
        t = std::min(t, glm::dot(e, e) / (2.0f * along));
    }
    return b.head + t * d;
}

}  // namespace

SegmentPoint point_segment_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = b - a;
    const float dd = glm::dot(d, d);
    SegmentPoint s;
    s.t = dd > 0.0f ? std::clamp(glm::dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
    s.closest = a + s.t * d;
    s.distance = glm::length(p - s.closest);
    return s;
}

namespace {

// Whether bone i is a leaf (no deform bone starts at its tail), and the unit direction of the
// deform bone ending at its head (zero when none).
struct Ends {
    bool leaf = true;
    glm::vec3 parent{0.0f};
};
Ends ends_of(size_t i, const std::vector<Bone>& bones, float tol) {
    Ends e;
    const Bone& b = bones[i];
    for (size_t j = 0; j < bones.size(); ++j) {
        if (j == i || !bones[j].deform) continue;
        if (glm::length(bones[j].head - b.tail) <= tol) e.leaf = false;
        if (glm::length(bones[j].tail - b.head) <= tol && glm::length(bones[j].tail - bones[j].head) > tol)
            e.parent = glm::normalize(bones[j].tail - bones[j].head);
    }
    return e;
}

}  // namespace

std::vector<Bone> source_bones(const std::vector<Bone>& bones, const TriangleBvh& surface, const InsideMesh& inside,
                               const WeightParams& params, std::vector<BoneTreatment>* treated) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Bone& b : bones) lo = glm::min(lo, glm::min(b.head, b.tail)), hi = glm::max(hi, glm::max(b.head, b.tail));
    const float tol = 1e-4f * glm::length(hi - lo);
    std::vector<Bone> out = bones;
    auto note = [&](size_t i, const char* how) {
        if (treated) treated->push_back({bones[i].name, how});
    };
    for (size_t i = 0; i < bones.size(); ++i) {
        const Bone& b = bones[i];
        if (!b.deform) continue;
        const Ends ends = ends_of(i, bones, tol);
        const bool head_inside = inside.inside(b.head);
        const float entry = head_inside ? 0.0f : surface.first_hit(b.head, b.tail, 0.0f, 1.0f);
        if (!ends.leaf && params.drop_outside_parents && entry >= params.outside_entry && entry < 1.0f) {
            out[i].deform = false;
            note(i, "starts outside the mesh and enters it late (a root on the ground): no heat, its children carry the flesh");
            continue;
        }
        if (glm::length(b.tail - b.head) <= tol || !ends.leaf || !head_inside || inside_fraction(b, inside) >= 0.5f) continue;
        out[i].tail = reaimed_tail(b, ends.parent, surface, std::abs(b.head.x) <= tol && std::abs(b.tail.x) <= tol);
        note(i, "leaf mostly outside the mesh: re-aimed through it");
        if (!params.leaf_stops_at_heads) continue;
        const glm::vec3 stopped = stopped_at_heads(out[i], bones, tol);
        if (glm::length(stopped - out[i].tail) > tol) {
            out[i].tail = stopped;
            note(i, "re-aimed leaf stopped where another bone's head is nearer than its own");
        }
    }
    if (std::none_of(out.begin(), out.end(), [](const Bone& b) { return b.deform; })) return bones;
    return out;
}

namespace {

bool descends_from(const std::vector<Bone>& bones, size_t j, size_t c) {
    size_t steps = 0;  // bounded, should a parent list loop
    for (int k = int(j); k >= 0 && size_t(k) < bones.size() && steps <= bones.size(); k = bones[size_t(k)].parent, ++steps)
        if (size_t(k) == c) return true;
    return false;
}

// The deform bone whose segment is nearest bone c's head, among those not starting there (its
// siblings on the same spot) and not in c's own chain (c and its descendants), or -1.
int nearest_other_bone(const std::vector<Bone>& bones, size_t c, float tol) {
    int best = -1;
    float best_d = std::numeric_limits<float>::max();
    for (size_t j = 0; j < bones.size(); ++j) {
        if (!bones[j].deform || glm::length(bones[j].head - bones[c].head) <= tol || descends_from(bones, j, c)) continue;
        const float d = point_segment_distance(bones[c].head, bones[j].head, bones[j].tail).distance;
        if (d < best_d) best_d = d, best = int(j);
    }
    return best;
}

}  // namespace

SourceSegments source_segments(const std::vector<Bone>& sources, Branches branches, std::vector<BoneTreatment>* treated) {
    SourceSegments s;
    s.segments = sources;
    s.owner.resize(sources.size());
    std::iota(s.owner.begin(), s.owner.end(), uint16_t(0));
    if (branches == Branches::Off) return s;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Bone& b : sources) lo = glm::min(lo, glm::min(b.head, b.tail)), hi = glm::max(hi, glm::max(b.head, b.tail));
    const float tol = 1e-4f * glm::length(hi - lo);
    for (size_t c = 0; c < sources.size(); ++c) {
        const int p = sources[c].parent;
        if (p < 0 || size_t(p) >= sources.size() || !sources[c].deform || !sources[size_t(p)].deform) continue;
        const Bone& parent = sources[size_t(p)];
        if (glm::length(sources[c].head - parent.tail) <= tol || glm::length(sources[c].head - parent.head) <= tol) continue;
        if (nearest_other_bone(sources, c, tol) != p) continue;  // the child starts in another bone's flesh
        Bone branch = parent;
        branch.tail = sources[c].head;
        s.segments.push_back(branch);
        s.owner.push_back(uint16_t(p));
        if (treated) treated->push_back({parent.name, "heats also through a branch to " + sources[c].name + "'s head"});
    }
    return s;
}

void segments_to_bones(std::vector<VertexSources>& sources, const std::vector<uint16_t>& owner) {
    for (VertexSources& v : sources) {
        uint8_t n = 0;
        for (uint8_t k = 0; k < v.count; ++k) {
            const uint16_t b = owner[v.bones[k]];
            if (std::find(v.bones.begin(), v.bones.begin() + n, b) == v.bones.begin() + n) v.bones[n++] = b;
        }
        v.count = n;
    }
}

VertexSources nearest_bones(const glm::vec3& position, const glm::vec3& normal, const std::vector<Bone>& bones,
                            const SourceOptions& options) {
    std::vector<Candidate> ranked;
    rank_bones(position, normal, bones, BoneSet(bones), options, ranked);
    return tied_sources(ranked, options.tie, [](const Candidate&) { return true; });
}

std::vector<VertexSources> nearest_visible_bones(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                                 std::span<const uint32_t> query, const std::vector<Bone>& bones,
                                                 const TriangleBvh& occluders, const SourceOptions& options, int threads,
                                                 const std::atomic<bool>* cancel) {
    std::vector<VertexSources> out(query.size());
    const BoneSet set(bones);
    std::atomic<size_t> next_block{0};
    constexpr size_t kBlock = 256;
    auto worker = [&] {
        std::vector<Candidate> ranked;
        for (;;) {
            const size_t begin = next_block.fetch_add(kBlock);
            if (begin >= query.size() || (cancel && cancel->load())) return;
            for (size_t q = begin; q < std::min(query.size(), begin + kBlock); ++q) {
                const uint32_t v = query[q];
                const glm::vec3 start = positions[v] - options.start_offset * normals[v];
                rank_bones(positions[v], normals[v], bones, set, options, ranked);
                out[q] = tied_sources(ranked, options.tie, [&](const Candidate& c) {
                    return !occluders.segment_blocked(start, c.closest, 0.0f, 1.0f - 1e-4f, int(v));
                });
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    return out;
}

}  // namespace rs
