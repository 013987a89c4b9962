#include "core/geom/mirror_yaw.h"

#include "core/geom/point_grid.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr size_t kScanSamples = 200;  // vertices whose mirror images the scan seeks
constexpr size_t kSamples = 2000;   // and the refinement
constexpr size_t kPool = 20000;     // the scan seeks them among at most this many vertices
constexpr float kTolerance = 0.01f; // of the diagonal, as mirror_match
constexpr float kStep = 2.0f;       // degrees between the scan's directions
constexpr int kRounds = 12;         // of the refinement at most (it stops once the normal settles)
constexpr float kPi = 3.14159265358979f;

std::vector<glm::vec3> every_nth(const std::vector<glm::vec3>& points, size_t most) {
    const size_t stride = std::max<size_t>(1, points.size() / most);
    std::vector<glm::vec3> out;
    for (size_t i = 0; i < points.size(); i += stride) out.push_back(points[i]);
    return out;
}

// The plane's normal in the mesh's frame that a turn by `degrees` takes to +X.
glm::vec3 normal_of(float degrees) {
    const float a = degrees * kPi / 180.0f;
    return {std::cos(a), 0.0f, std::sin(a)};
}

glm::vec3 mirrored(const glm::vec3& p, const glm::vec3& n, float d) { return p - 2.0f * (glm::dot(n, p) - d) * n; }

// The share of the samples whose image across the plane n.x = d has a point in the grid.
float share(const std::vector<glm::vec3>& samples, const PointGrid& grid, const glm::vec3& n, float d) {
    size_t matched = 0;
    for (const glm::vec3& p : samples) matched += grid.any_near(mirrored(p, n, d));
    return float(matched) / float(samples.size());
}

struct Plane {
    glm::vec3 n{1.0f, 0.0f, 0.0f};
    float d = 0.0f, match = 0.0f;
};

// The best plane with normal n among three offsets: through the origin (a character modelled
// centred, holding a prop), through the samples' centroid (mirror twins balance about it) and
// through the middle of their span.
Plane best_offset(const std::vector<glm::vec3>& samples, const PointGrid& grid, const glm::vec3& n, const glm::vec3& centroid) {
    float lo = 1e30f, hi = -1e30f;
    for (const glm::vec3& p : samples) lo = std::min(lo, glm::dot(n, p)), hi = std::max(hi, glm::dot(n, p));
    Plane best{n, 0.0f, -1.0f};
    for (float d : {0.0f, glm::dot(n, centroid), 0.5f * (lo + hi)}) {
        const float m = share(samples, grid, n, d);
        if (m > best.match) best = {n, d, m};
    }
    return best;
}

// The plane made exact from mirror pairs: each sample and the vertex nearest its image (its
// twin, on a symmetric mesh) differ along the normal, and lie either side of the plane at
// equal distances. The differences, summed with one sign (the far pairs weigh most, where the
// direction is surest), give the normal (kept level: the character stands), their midpoints
// the offset. Each round's pairs are found with the better plane, until the normal settles.
Plane refined(Plane plane, const std::vector<glm::vec3>& samples, const std::vector<glm::vec3>& all, const PointGrid& grid) {
    for (int round = 0; round < kRounds; ++round) {
        glm::vec3 sum(0.0f);
        std::vector<std::pair<glm::vec3, glm::vec3>> pairs;
        for (const glm::vec3& p : samples) {
            const glm::vec3 image = mirrored(p, plane.n, plane.d);
            float nearest = 1e30f;
            glm::vec3 twin(0.0f);
            grid.near(image, [&](uint32_t i) {
                const float dist = glm::length(all[i] - image);
                if (dist < nearest) nearest = dist, twin = all[i];
            });
            if (nearest == 1e30f) continue;
            glm::vec3 v = p - twin;
            v.y = 0.0f;
            sum += glm::dot(v, plane.n) < 0.0f ? -v : v;
            pairs.emplace_back(p, twin);
        }
        if (!(glm::length(sum) > 0.0f)) return plane;
        const glm::vec3 before = plane.n;
        plane.n = glm::normalize(sum);
        double d = 0.0;
        for (const auto& [p, twin] : pairs) d += double(glm::dot(plane.n, 0.5f * (p + twin)));
        plane.d = float(d / double(pairs.size()));
        if (glm::dot(before, plane.n) > std::cos(1e-5f)) break;  // settled: under a thousandth of a degree
    }
    return plane;
}

// An angle in degrees as the equivalent one in (-45, 45] (quarter turns are the facing's).
float within_a_quarter(float degrees) {
    float a = degrees - 90.0f * std::round(degrees / 90.0f);
    return a <= -45.0f ? a + 90.0f : a;
}

}  // namespace

MirrorYaw find_mirror_yaw(const Mesh& mesh) {
    MirrorYaw out;
    if (mesh.positions.size() < 8) return out;
    const float tolerance = kTolerance * glm::length(compute_bounds(mesh).size());
    if (!(tolerance > 0.0f)) return out;
    const std::vector<glm::vec3> scan = every_nth(mesh.positions, kScanSamples), samples = every_nth(mesh.positions, kSamples),
                                 pool = every_nth(mesh.positions, kPool);
    const PointGrid pool_grid(pool, tolerance);
    glm::vec3 centroid(0.0f);
    for (const glm::vec3& p : samples) centroid += p / float(samples.size());
    // The scan: every direction of a level normal (n and -n are one plane: half a circle).
    Plane best, square;
    for (float a = -90.0f; a < 90.0f; a += kStep) {
        const Plane p = best_offset(scan, pool_grid, normal_of(a), centroid);
        if (p.match > best.match) best = p;
        if ((a == 0.0f || a == -90.0f) && p.match > square.match) square = p;
    }
    out.square_match = square.match;
    out.match = best.match;
    if (best.match < square.match + kYawMargin) return out;
    const PointGrid grid(mesh.positions, tolerance);
    const Plane exact = refined(best, samples, mesh.positions, grid);
    out.degrees = within_a_quarter(std::atan2(exact.n.z, exact.n.x) * 180.0f / kPi);
    out.match = share(samples, pool_grid, exact.n, exact.d);
    return out;
}

glm::vec3 yawed(const glm::vec3& p, float degrees) {
    const float a = degrees * kPi / 180.0f, c = std::cos(a), s = std::sin(a);
    return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}

void yaw_about_up(Mesh& mesh, float degrees) {
    if (degrees == 0.0f) return;
    for (glm::vec3& p : mesh.positions) p = yawed(p, degrees);
    for (glm::vec3& n : mesh.normals) n = yawed(n, degrees);
}

}  // namespace rs
