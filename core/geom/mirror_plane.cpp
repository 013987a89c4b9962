#include "core/geom/mirror_plane.h"

#include "core/geom/point_grid.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr size_t kSamples = 4000;
constexpr float kTolerance = 0.01f;  // of the diagonal: a vertex's mirror image "has a vertex"

// The vertices visited: every one on a small mesh, an even stride through a large one.
size_t sample_stride(size_t n) { return std::max<size_t>(1, n / kSamples); }

// The peak of the votes, in bins of `width`: the centre of the fullest bin (the lowest of
// equals). The votes are midpoints between vertices, so the bins span at most the mesh's width
// over `width` (a few hundred here): a flat histogram, not a map (millions of votes on a
// large mesh).
float peak(const std::vector<float>& votes, float width) {
    const auto bin = [width](float v) { return static_cast<long long>(std::floor(v / width)); };
    const auto [lo, hi] = std::minmax_element(votes.begin(), votes.end());
    const long long first = bin(*lo);
    std::vector<int> counts(size_t(bin(*hi) - first + 1), 0);
    for (float v : votes) ++counts[size_t(bin(v) - first)];
    const size_t best = size_t(std::max_element(counts.begin(), counts.end()) - counts.begin());
    return (float(first + static_cast<long long>(best)) + 0.5f) * width;
}

// The plane most vertex pairs agree on: two vertices in the same place in Y and Z (within the
// tolerance) vote for the plane halfway between them in X. True mirror pairs all vote for the
// plane; other pairs spread their votes. The peak is found in bins of a quarter of the
// tolerance, then again within that bin in bins 64 times finer.
float voted_plane(const Mesh& mesh, float tolerance) {
    std::vector<glm::vec3> yz;
    yz.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) yz.push_back({0.0f, p.y, p.z});
    const PointGrid grid(yz, tolerance);
    std::vector<float> votes;
    const size_t stride = sample_stride(yz.size());
    for (size_t v = 0; v < yz.size(); v += stride)
        grid.near(yz[v], [&](uint32_t q) {
            if (q != v) votes.push_back(0.5f * (mesh.positions[v].x + mesh.positions[q].x));
        });
    if (votes.empty()) return 0.0f;
    const float coarse = 0.25f * tolerance, c = peak(votes, coarse);
    std::vector<float> near;
    for (float v : votes)
        if (std::abs(v - c) <= coarse) near.push_back(v);
    return peak(near, coarse / 64.0f);
}

// The share of sampled vertices whose image across x = c has a vertex in `grid` (built over
// the positions with the tolerance): one grid serves every candidate plane.
float match_in(const Mesh& mesh, const PointGrid& grid, float c) {
    const size_t n = mesh.positions.size(), stride = sample_stride(n);
    size_t samples = 0, matched = 0;
    for (size_t v = 0; v < n; v += stride, ++samples) {
        const glm::vec3& p = mesh.positions[v];
        matched += grid.any_near({2.0f * c - p.x, p.y, p.z});
    }
    return float(matched) / float(samples);
}

}  // namespace

float mirror_match(const Mesh& mesh, float c) {
    if (mesh.positions.empty()) return 0.0f;
    const float tolerance = kTolerance * glm::length(compute_bounds(mesh).size());
    if (!(tolerance > 0.0f)) return 1.0f;  // a single point is its own image
    return match_in(mesh, PointGrid(mesh.positions, tolerance), c);
}

MirrorGuess quick_mirror_plane(const Mesh& mesh) {
    if (mesh.positions.empty()) return {};
    const Bounds b = compute_bounds(mesh);
    const float tolerance = kTolerance * glm::length(b.size());
    if (!(tolerance > 0.0f)) return {0.0f, 1.0f};  // a single point is its own image
    const PointGrid grid(mesh.positions, tolerance);
    const MirrorGuess zero{0.0f, match_in(mesh, grid, 0.0f)}, centre{b.center().x, match_in(mesh, grid, b.center().x)};
    return centre.match > zero.match ? centre : zero;
}

float find_mirror_plane(const Mesh& mesh) {
    if (mesh.positions.empty()) return 0.0f;
    const Bounds b = compute_bounds(mesh);
    const float tolerance = kTolerance * glm::length(b.size());
    if (!(tolerance > 0.0f)) return 0.0f;
    const PointGrid grid(mesh.positions, tolerance);
    const float at_zero = match_in(mesh, grid, 0.0f);
    float best = 0.0f, best_match = at_zero;
    for (float c : {b.center().x, voted_plane(mesh, tolerance)}) {
        const float m = match_in(mesh, grid, c);
        if (m > best_match) best = c, best_match = m;
    }
    return best_match > 2.0f * at_zero ? best : 0.0f;
}

void shift_x(Mesh& mesh, float dx) {
    for (glm::vec3& p : mesh.positions) p.x += dx;
}

}  // namespace rs
