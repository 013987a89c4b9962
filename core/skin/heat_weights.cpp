// compute_skin_weights: bone heat diffusion (Baran and Popovic, "Automatic Rigging and
// Animation of 3D Characters", SIGGRAPH 2007), made to never fail.
//
// The method. Bone j's weight w_j (one value per vertex) is the steady heat on the surface
// when each vertex is heated by its nearest bone, if it sees that bone:
//
//     (-L + M H) w_j = M H p_j                                           (one solve per bone)
//
//   L    n x n cotangent Laplacian (negative semi-definite, core/skin/cotan_laplacian.h).
//   M    n x n lumped mass (vertex areas). Baran writes -Delta w + H w = H p with the
//        area-normalised Laplacian Delta = M^-1 L; multiplying by M makes the matrix symmetric
//        positive definite, and scale free: L is dimensionless, M ~ length^2, H ~ 1/length^2.
//   H    diagonal, H_ii = c / d_i^2, d_i the distance from vertex i to its nearest bone when
//        the segment to that bone's closest point crosses no triangle, and H_ii = 0 when it
//        does (the vertex then takes its heat from its neighbours). Which bone is nearest, and
//        what "sees" means, is core/skin/bone_distance.h. c = WeightParams::heat = 4: Baran
//        suggests c ~ 1, which in this normalisation blends over twice the width artists
//        paint (the blend length scales as d / sqrt(c)); leave-one-out over the 14 reference
//        characters chooses c = 4 among 3, 4 and 5 (core/skin/weight_params.h). On
//        RigStudio's own skeleton the posed-deformation test chooses c = 2.5
//        (rig_weight_params).
//   p_j  p_ij = 1/k when bone j is one of the k (tied) bones heating vertex i, else 0.
//
// Since sum_j p_j = 1 wherever H > 0, the weights of a piece sum to 1 everywhere; and since
// -L has non-negative edge weights (intrinsic Delaunay), -L + MH is an M-matrix: w_j >= 0.
// The bones heat through their source segments (source_bones, core/skin/bone_distance.h):
// leaves whose guessed tail points out of the body, and roots standing outside it, are
// treated first; the report lists each treated bone.
//
// Solving. The matrix is the same for every bone, so it is factored once (over every heated
// piece at once: pieces are independent blocks) and each bone costs two triangular solves,
// run on options.threads threads, that visit only the part of the factor the bone's heat
// reaches (core/skin/local_solver.h). On a body of 163 bones most bones are a finger or a
// face bone, and their solves touch a small part of the factor.
//
// The hard cases, one by one:
//  * Seams (glTF and OBJ split vertices at UV and normal seams) and duplicated, unwelded
//    vertices: positions are welded for the solve (exact duplicates, and any within 1e-6 of
//    the bounding box diagonal), and every original vertex takes the weights of its welded
//    vertex, so all copies of a position get the same weights and seams cannot tear.
//  * Non-manifold edges and vertices, open boundaries: the tufted Laplacian (Sharp and Crane
//    2020) handles any triangle soup, so a fin or a T-junction of sheets is diffused across
//    like any other surface, not cut off.
//  * Degenerate and needle triangles: mollified edge lengths and intrinsic Delaunay flips
//    (same reference) give finite, non-negative cotangent weights; triangles whose corners
//    weld together are dropped.
//  * Tiny or huge scales: the equation is scale free (above); the only lengths used are
//    relative (weld tolerance, ray start offset, distance clamp), so weights of a mesh and
//    bones scaled by 1000 or 0.001 are the same.
//  * Disconnected pieces (eyes, teeth, clothes, a body made of separate parts): each
//    connected piece is its own block of the system. Visibility is tested against the whole
//    mesh; a piece from which no vertex sees its nearest bone that way (a shirt over a body:
//    every ray to the spine crosses the skin) is tested again against its own triangles only
//    (reported as heat, with that reason); a piece that still sees nothing (every vertex's
//    nearest bone hidden behind the piece itself) is heated by the nearest bone of every
//    vertex without looking, reported as "nearest-heat".
//  * Vertices whose nearest bone is hidden, inside a heated piece, get H = 0 and take their
//    neighbours' heat (an armpit, the inside of a thigh facing the other leg).
//  * Bones partly or wholly outside the mesh: distances still rank them, and their hidden
//    parts simply heat nothing; leaf bones mostly outside are re-aimed (above).
//  * Vertices in no triangle: weighted by proximity (inverse distance to the nearest bones).
//  * The factorisation failing (it should not: the matrix is an M-matrix with a positive
//    diagonal on every piece): each piece is factored alone, and a piece that still fails is
//    weighted by proximity, with the reason in the report.
//  * Non-deform bones are never sources, so their weight is 0 everywhere.
// On a mirror-symmetric mesh with mirror-symmetric bones the solved weights are averaged with
// their mirror image (core/skin/mirror_weights.h): the solve is symmetric only up to the
// order of floating-point sums and ties, this makes the result symmetric by construction.
// Every vertex then keeps its options.max_influences largest weights, pruned of tiny ones and
// renormalised (prune_and_normalize, core/skin/prune_weights.cpp). Last, a piece that gives
// most of its weight to one bone is bound wholly to it (core/skin/rigid_pieces.h).
#include "core/base/parallel_for.h"
#include "core/geom/point_grid.h"
#include "core/skin/bone_distance.h"
#include "core/skin/cotan_laplacian.h"
#include "core/skin/local_solver.h"
#include "core/skin/mirror_weights.h"
#include "core/skin/prune_weights.h"
#include "core/skin/rigid_pieces.h"
#include "core/skin/skin_weights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace rs {

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;

constexpr double kSkip = 1e-5;      // backward solve: subtrees below this are left at 0
constexpr double kKeep = 1e-4;      // solved weights below this are not kept per vertex
constexpr float kWeldTolerance = 1e-6f;  // of the bounding box diagonal
constexpr float kMirrorTolerance = 1e-4f;  // of the diagonal: a vertex or bone and its mirror image

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void check_cancel(const WeightOptions& o) {
    if (o.cancel && o.cancel->load()) throw WeightsCancelled();
}

void report_progress(const WeightOptions& o, float f) {
    if (o.progress) o.progress(std::clamp(f, 0.0f, 1.0f));
}

// ---- welding -------------------------------------------------------------------------------

struct Welded {
    std::vector<glm::vec3> positions;  // one per welded vertex
    std::vector<uint32_t> of;          // original vertex -> welded vertex
    std::vector<uint32_t> triangles;   // welded indices, 3 per triangle, no index repeated
    float diagonal = 0.0f;             // of the bounding box
};

// Welds positions closer than kWeldTolerance of the bounding box diagonal, so exact duplicates
// (seams) and near-duplicates become one vertex: each vertex joins the earliest earlier vertex
// within the tolerance that was not itself joined to another. Triangles whose corners weld
// together are dropped.
Welded weld(const Mesh& mesh) {
    Welded w;
    const Bounds b = compute_bounds(mesh);
    w.diagonal = glm::length(b.size());
    const PointGrid grid(mesh.positions, kWeldTolerance * w.diagonal);
    constexpr uint32_t kNone = 0xffffffffu;
    std::vector<uint32_t> kept(mesh.positions.size(), kNone);  // per kept vertex: its welded index
    w.of.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        uint32_t first = uint32_t(i);
        grid.near(mesh.positions[i], [&](uint32_t j) {
            if (j < first && kept[j] != kNone) first = j;
        });
        if (first == i) kept[i] = uint32_t(w.positions.size()), w.positions.push_back(mesh.positions[i]);
        w.of[i] = kept[first];
    }
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        const uint32_t a = w.of[mesh.indices[f]], b2 = w.of[mesh.indices[f + 1]], c = w.of[mesh.indices[f + 2]];
        if (a != b2 && b2 != c && a != c) w.triangles.insert(w.triangles.end(), {a, b2, c});
    }
    return w;
}

// Connected pieces of the welded triangles (union-find): label per welded vertex, -1 for a
// vertex in no triangle; pieces numbered by their first vertex.
std::vector<int> piece_labels(const Welded& w, int& count) {
    std::vector<uint32_t> root(w.positions.size());
    std::iota(root.begin(), root.end(), 0u);
    auto find = [&](uint32_t v) {
        while (root[v] != v) v = root[v] = root[root[v]];
        return v;
    };
    std::vector<char> used(w.positions.size(), 0);
    for (size_t f = 0; f < w.triangles.size(); f += 3)
        for (int k = 0; k < 3; ++k) {
            used[w.triangles[f + k]] = 1;
            const uint32_t a = find(w.triangles[f + k]), b = find(w.triangles[f + (k + 1) % 3]);
            if (a != b) root[std::max(a, b)] = std::min(a, b);
        }
    std::vector<int> label(w.positions.size(), -1), of_root(w.positions.size(), -1);
    count = 0;
    for (uint32_t v = 0; v < w.positions.size(); ++v) {
        if (!used[v]) continue;
        const uint32_t r = find(v);
        if (of_root[r] < 0) of_root[r] = count++;
        label[v] = of_root[r];
    }
    return label;
}

// Area-weighted normals of the welded vertices (zero for a vertex with no area around it).
std::vector<glm::vec3> welded_normals(const Welded& w) {
    std::vector<glm::vec3> n(w.positions.size(), glm::vec3(0.0f));
    for (size_t f = 0; f < w.triangles.size(); f += 3) {
        const glm::vec3 &a = w.positions[w.triangles[f]], &b = w.positions[w.triangles[f + 1]], &c = w.positions[w.triangles[f + 2]];
        const glm::vec3 fn = glm::cross(b - a, c - a);
        for (int k = 0; k < 3; ++k) n[w.triangles[f + k]] += fn;
    }
    for (glm::vec3& v : n) {
        const float len = glm::length(v);
        v = len > 0.0f ? v / len : glm::vec3(0.0f);
    }
    return n;
}

float mean_edge_length(const Welded& w) {
    double sum = 0.0;
    for (size_t f = 0; f < w.triangles.size(); f += 3)
        for (int k = 0; k < 3; ++k) sum += glm::length(w.positions[w.triangles[f + k]] - w.positions[w.triangles[f + (k + 1) % 3]]);
    return w.triangles.empty() ? 0.0f : float(sum / double(w.triangles.size()));
}

// ---- heat sources per piece ------------------------------------------------------------------

struct Pieces {
    std::vector<int> label;                 // per welded vertex, -1: in no triangle
    int count = 0;
    std::vector<std::vector<uint32_t>> vertices;  // per piece, its welded vertices
    std::vector<PieceReport> report;        // per piece
};

Pieces find_pieces(const Welded& w) {
    Pieces p;
    p.label = piece_labels(w, p.count);
    p.vertices.resize(size_t(p.count));
    p.report.resize(size_t(p.count));
    for (uint32_t v = 0; v < w.positions.size(); ++v)
        if (p.label[v] >= 0) p.vertices[size_t(p.label[v])].push_back(v);
    for (uint32_t o = 0; o < w.of.size(); ++o)
        if (p.label[w.of[o]] >= 0) ++p.report[size_t(p.label[w.of[o]])].vertices;
    return p;
}

// The triangles of each piece (for the second visibility test of a piece that sees nothing).
std::vector<std::vector<uint32_t>> piece_triangles(const Welded& w, const Pieces& p) {
    std::vector<std::vector<uint32_t>> t(size_t(p.count));
    for (size_t f = 0; f < w.triangles.size(); f += 3) {
        auto& list = t[size_t(p.label[w.triangles[f]])];
        list.insert(list.end(), w.triangles.begin() + ptrdiff_t(f), w.triangles.begin() + ptrdiff_t(f) + 3);
    }
    return t;
}

bool any_source(const std::vector<VertexSources>& s, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
        if (s[i].count > 0) return true;
    return false;
}

// Sources of every welded vertex in a triangle (indexed by welded vertex), piece by piece
// with the fallbacks described at the top of this file. `all` holds every welded triangle.
std::vector<VertexSources> heat_sources(const Welded& w, const std::vector<glm::vec3>& normals, const TriangleBvh& all, Pieces& p,
                                        const std::vector<Bone>& bones, const SourceOptions& so, const WeightOptions& o) {
    std::vector<uint32_t> query;
    std::vector<size_t> piece_begin;
    for (const auto& verts : p.vertices) piece_begin.push_back(query.size()), query.insert(query.end(), verts.begin(), verts.end());
    piece_begin.push_back(query.size());
    std::vector<VertexSources> found = nearest_visible_bones(w.positions, normals, query, bones, all, so, o.threads, o.cancel);
    check_cancel(o);
    std::vector<VertexSources> out(w.positions.size());
    std::vector<std::vector<uint32_t>> own;  // per piece, built on first need
    for (int piece = 0; piece < p.count; ++piece) {
        const size_t b = piece_begin[size_t(piece)], e = piece_begin[size_t(piece) + 1];
        PieceReport& r = p.report[size_t(piece)];
        r.method = "heat";
        if (!any_source(found, b, e)) {
            if (own.empty()) own = piece_triangles(w, p);
            const TriangleBvh alone(w.positions, own[size_t(piece)]);
            const std::span<const uint32_t> q(query.data() + b, e - b);
            const std::vector<VertexSources> again = nearest_visible_bones(w.positions, normals, q, bones, alone, so, o.threads, o.cancel);
            std::copy(again.begin(), again.end(), found.begin() + ptrdiff_t(b));
            check_cancel(o);
            if (any_source(found, b, e)) {
                r.reason = "nearest bones hidden by the rest of the mesh: visibility tested against this piece alone";
            } else {
                for (size_t i = b; i < e; ++i) found[i] = nearest_bones(w.positions[query[i]], normals[query[i]], bones, so);
                r.method = "nearest-heat";
                r.reason = "no vertex sees its nearest bone, even alone: each vertex heated by its nearest bone";
            }
        }
        for (size_t i = b; i < e; ++i) out[query[i]] = found[i];
    }
    return out;
}

// ---- the heat system -------------------------------------------------------------------------

// One block of the system: a set of welded vertices (whole pieces), the lower triangle of
// -L + M H over them (system-indexed) and its solver.
struct HeatSystem {
    std::vector<uint32_t> vertices;  // system row -> welded vertex
    SpMat lower;                     // -L on and below the diagonal, until factor_system adds M H
    std::vector<int> diagonal;       // per row: where its diagonal is in lower's values
    LocalSolver solver;
};

// The lower triangle of -L over `vertices` (whole pieces), built column by column, and its
// ordering (which needs no values, so it runs before the heat is known); nullptr when the
// analysis fails.
std::unique_ptr<HeatSystem> prepare_system(const CotanLaplacian& lap, std::vector<uint32_t> vertices, std::vector<int>& row_of) {
    auto s = std::make_unique<HeatSystem>();
    s->vertices = std::move(vertices);
    const size_t n = s->vertices.size();
    for (size_t r = 0; r < n; ++r) row_of[s->vertices[r]] = int(r);
    std::vector<int> outer(n + 1, 0), inner;
    std::vector<double> values;
    std::vector<std::pair<int, double>> column;
    s->diagonal.resize(n);
    for (size_t r = 0; r < n; ++r) {
        column.clear();
        for (SpMat::InnerIterator it(lap.L, int(s->vertices[r])); it; ++it)
            if (row_of[size_t(it.row())] >= int(r)) column.emplace_back(row_of[size_t(it.row())], -it.value());
        std::sort(column.begin(), column.end());
        s->diagonal[r] = int(inner.size());  // the smallest row of the column is its diagonal
        for (auto [row, value] : column) inner.push_back(row), values.push_back(value);
        outer[r + 1] = int(inner.size());
    }
    s->lower = Eigen::Map<const SpMat>(Eigen::Index(n), Eigen::Index(n), Eigen::Index(inner.size()), outer.data(), inner.data(), values.data());
    for (uint32_t v : s->vertices) row_of[v] = -1;
    if (!s->solver.analyze(s->lower)) return nullptr;
    return s;
}

// Adds M H to the diagonal and factors.
bool factor_system(HeatSystem& s, const CotanLaplacian& lap, const std::vector<double>& h) {
    for (size_t r = 0; r < s.vertices.size(); ++r) s.lower.valuePtr()[s.diagonal[r]] += lap.mass[s.vertices[r]] * h[s.vertices[r]];
    return s.solver.factor(s.lower);
}

std::vector<uint32_t> all_piece_vertices(const Pieces& p) {
    std::vector<uint32_t> all;
    for (const auto& v : p.vertices) all.insert(all.end(), v.begin(), v.end());
    return all;
}

// Factors all heated pieces together (`all`, prepared beside the visibility); if that fails,
// each piece alone, and pieces that still fail are marked for proximity.
using Systems = std::vector<std::unique_ptr<HeatSystem>>;

Systems factor_systems(const CotanLaplacian& lap, const std::vector<double>& h, Pieces& p, std::unique_ptr<HeatSystem> all,
                       std::vector<char>& proximity_piece) {
    Systems systems;
    if (p.count == 0) return systems;
    if (all && factor_system(*all, lap, h)) {
        systems.push_back(std::move(all));
        return systems;
    }
    std::vector<int> row_of(size_t(lap.L.rows()), -1);
    for (int piece = 0; piece < p.count; ++piece) {
        std::unique_ptr<HeatSystem> s = prepare_system(lap, p.vertices[size_t(piece)], row_of);
        if (s && factor_system(*s, lap, h)) {
            systems.push_back(std::move(s));
            continue;
        }
        proximity_piece[size_t(piece)] = 1;
        p.report[size_t(piece)].method = "proximity";
        p.report[size_t(piece)].reason = "factorisation failed";
    }
    return systems;
}

// Right-hand sides: per bone, the system rows it heats and M_ii H_ii p_ij there.
struct BoneRhs {
    std::vector<int> rows;
    std::vector<double> values;
};

std::vector<BoneRhs> right_hand_sides(const HeatSystem& s, const std::vector<VertexSources>& src, const CotanLaplacian& lap,
                                      const std::vector<double>& h, size_t bone_count) {
    std::vector<BoneRhs> rhs(bone_count);
    for (size_t r = 0; r < s.vertices.size(); ++r) {
        const uint32_t v = s.vertices[r];
        const VertexSources& vs = src[v];
        for (int k = 0; k < vs.count; ++k) {
            rhs[vs.bones[size_t(k)]].rows.push_back(int(r));
            rhs[vs.bones[size_t(k)]].values.push_back(lap.mass[v] * h[v] / vs.count);
        }
    }
    return rhs;
}

// Solves every bone of every system on options.threads threads; returns per welded vertex its
// (bone, weight) list.
std::vector<std::vector<std::pair<int, float>>> solve_bones(const Systems& systems, const std::vector<VertexSources>& src,
                                                            const CotanLaplacian& lap, const std::vector<double>& h, size_t bones,
                                                            size_t welded, const WeightOptions& o, float progress_from) {
    struct Job {
        size_t system;
        const BoneRhs* rhs;
        uint16_t bone;
    };
    std::vector<std::vector<BoneRhs>> rhs;
    std::vector<Job> jobs;
    for (const auto& s : systems) rhs.push_back(right_hand_sides(*s, src, lap, h, bones));
    for (size_t s = 0; s < systems.size(); ++s)
        for (size_t b = 0; b < bones; ++b)
            if (!rhs[s][b].rows.empty()) jobs.push_back({s, &rhs[s][b], uint16_t(b)});
    std::vector<std::vector<std::pair<int, float>>> dense(welded);
    std::mutex merge;
    std::atomic<size_t> next{0};
    size_t done = 0;
    auto worker = [&] {
        std::vector<LocalSolver::Workspace> ws(systems.size());
        std::vector<std::pair<int, float>> x;
        for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            if (o.cancel && o.cancel->load()) return;
            const Job& job = jobs[j];
            const HeatSystem& system = *systems[job.system];
            auto& w = ws[job.system];
            if (w.y.empty()) w = system.solver.workspace();
            x.clear();
            system.solver.solve(job.rhs->rows, job.rhs->values, w, x, kSkip, kKeep);
            std::lock_guard<std::mutex> lock(merge);  // also keeps progress calls one at a time
            for (auto [row, value] : x) dense[system.vertices[size_t(row)]].emplace_back(job.bone, value);
            report_progress(o, progress_from + (1.0f - progress_from) * float(++done) / float(jobs.size()));
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, o.threads); ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    check_cancel(o);
    return dense;
}

// Inverse-distance weights (1/d^4) over the 8 nearest deform bones: the fallback for vertices
// the heat solve cannot reach.
std::vector<std::pair<int, float>> proximity_weights(const glm::vec3& p, const std::vector<Bone>& bones, float min_distance) {
    std::vector<std::pair<float, int>> d;
    for (size_t b = 0; b < bones.size(); ++b)
        if (bones[b].deform) d.emplace_back(std::max(point_segment_distance(p, bones[b].head, bones[b].tail).distance, min_distance), int(b));
    std::sort(d.begin(), d.end());
    d.resize(std::min<size_t>(d.size(), 8));
    std::vector<std::pair<int, float>> out;
    for (auto [dist, b] : d) out.emplace_back(b, std::pow(d.front().first / dist, 4.0f));
    return out;
}

// Input no caller should pass (load_mesh rejects such meshes) is an std::invalid_argument.
void validate(const Mesh& mesh, const std::vector<Bone>& bones) {
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x + p.y + p.z)) throw std::invalid_argument("the mesh has a non-finite vertex position");
    for (uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) throw std::invalid_argument("the mesh has a triangle index out of range");
    if (std::none_of(bones.begin(), bones.end(), [](const Bone& b) { return b.deform; }))
        throw std::invalid_argument("no deform bone to weight the mesh to");
    if (bones.size() > 65535) throw std::invalid_argument("more than 65535 bones");
    for (const Bone& b : bones)
        if (!std::isfinite(b.head.x + b.head.y + b.head.z + b.tail.x + b.tail.y + b.tail.z))
            throw std::invalid_argument("bone " + b.name + " has a non-finite position");
}


// The welded results copied to every original vertex; vertices the heat did not reach (in
// no triangle, in a piece whose factorisation failed) are weighted by proximity first.
SkinWeights final_weights(const Mesh& mesh, const Welded& w, const Pieces& pieces, const std::vector<char>& proximity_piece,
                          std::vector<std::vector<std::pair<int, float>>>& dense, const std::vector<Bone>& sources,
                          float min_distance, int slots, float prune, int threads) {
    std::vector<uint16_t> wb(w.positions.size() * size_t(slots));
    std::vector<float> ww(w.positions.size() * size_t(slots));
    parallel_for(w.positions.size(), threads, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            const int piece = pieces.label[v];
            if (piece < 0 || proximity_piece[size_t(piece)] || dense[v].empty())
                dense[v] = proximity_weights(w.positions[v], sources, min_distance);
            prune_and_normalize(dense[v], slots, &wb[v * size_t(slots)], &ww[v * size_t(slots)], prune);
        }
    });
    SkinWeights out;
    out.slots = slots;
    out.bones.resize(mesh.vertex_count() * size_t(slots));
    out.weights.resize(mesh.vertex_count() * size_t(slots));
    for (size_t o = 0; o < mesh.vertex_count(); ++o) {
        std::copy_n(&wb[w.of[o] * size_t(slots)], slots, &out.bones[o * size_t(slots)]);
        std::copy_n(&ww[w.of[o] * size_t(slots)], slots, &out.weights[o * size_t(slots)]);
    }
    return out;
}

// The report's pieces, with one more entry for the vertices in no triangle (if any).
std::vector<PieceReport> piece_reports(const Welded& w, const Pieces& pieces) {
    std::vector<PieceReport> out = pieces.report;
    size_t loose = 0;
    for (uint32_t o = 0; o < w.of.size(); ++o) loose += pieces.label[w.of[o]] < 0;
    if (loose > 0) out.push_back({loose, "proximity", "vertices in no triangle", ""});
    return out;
}

}  // namespace

SkinWeights compute_skin_weights(const Mesh& mesh, const std::vector<Bone>& bones, const WeightOptions& options, WeightReport* report) {
    validate(mesh, bones);
    WeightReport local;
    WeightReport& r = report ? *report : local;
    const auto start = Clock::now();
    auto t = start;
    auto stage = [&](const char* name) { r.timings_ms[name] = ms_since(t), t = Clock::now(); };
    check_cancel(options);
    report_progress(options, 0.0f);
    const Welded w = weld(mesh);
    Pieces pieces = find_pieces(w);
    const std::vector<glm::vec3> normals = welded_normals(w);
    stage("weld");

    // The Laplacian and the system's ordering depend on the surface only: with two threads or
    // more they are computed beside the bones' visibility (the future waits for them, also when
    // an exception leaves early).
    struct Surface {
        CotanLaplacian lap;
        std::unique_ptr<HeatSystem> all;
        double lap_ms = 0.0, order_ms = 0.0;
    };
    std::future<Surface> surface_future = std::async(options.threads > 1 ? std::launch::async : std::launch::deferred, [&] {
        Surface out;
        auto t0 = Clock::now();
        out.lap = cotan_laplacian(w.positions, w.triangles);
        out.lap_ms = ms_since(t0), t0 = Clock::now();
        std::vector<int> row_of(w.positions.size(), -1);
        if (pieces.count > 0) out.all = prepare_system(out.lap, all_piece_vertices(pieces), row_of);
        out.order_ms = ms_since(t0);
        return out;
    });
    const TriangleBvh bvh(w.positions, w.triangles);
    const std::vector<Bone> sources = source_bones(bones, bvh, InsideMesh(mesh), options.params, &r.bones);
    stage("bones");
    SourceOptions so;
    so.start_offset = 1e-3f * mean_edge_length(w);
    so.min_distance = 1e-4f * w.diagonal;
    so.normal_bias = options.params.normal_bias;
    const SourceSegments segments = source_segments(sources, options.params.branches, &r.bones);
    std::vector<VertexSources> src = heat_sources(w, normals, bvh, pieces, segments.segments, so, options);
    segments_to_bones(src, segments.owner);
    stage("visibility");
    report_progress(options, 0.15f);

    Surface surface = surface_future.get();
    const CotanLaplacian& lap = surface.lap;
    r.timings_ms["laplacian (beside bones and visibility)"] = surface.lap_ms;
    r.timings_ms["ordering (beside bones and visibility)"] = surface.order_ms;
    t = Clock::now();
    std::vector<double> h(w.positions.size(), 0.0);
    for (size_t v = 0; v < h.size(); ++v)
        if (src[v].count > 0) h[v] = options.params.heat / (double(src[v].distance) * double(src[v].distance));
    check_cancel(options);
    std::vector<char> proximity_piece(size_t(pieces.count), 0);
    const Systems systems = factor_systems(lap, h, pieces, std::move(surface.all), proximity_piece);
    stage("factor");
    report_progress(options, 0.3f);
    check_cancel(options);

    auto dense = solve_bones(systems, src, lap, h, bones.size(), w.positions.size(), options, 0.3f);
    stage("solve");
    if (options.params.symmetrize)
        r.symmetric = symmetrize_weights(dense, mirror_points(w.positions, kMirrorTolerance * w.diagonal),
                                         mirror_bones(sources, 10.0f * kMirrorTolerance * w.diagonal), options.threads);
    SkinWeights out = final_weights(mesh, w, pieces, proximity_piece, dense, sources, so.min_distance, options.max_influences > 4 ? 8 : 4,
                                   options.params.prune, options.threads);
    r.pieces = piece_reports(w, pieces);
    r.piece_of_vertex.resize(mesh.vertex_count());
    for (size_t o = 0; o < mesh.vertex_count(); ++o) r.piece_of_vertex[o] = pieces.label[w.of[o]];
    for (const RigidPiece& rigid : make_pieces_rigid(out, r.piece_of_vertex, pieces.count, options.params.rigid_share))
        r.pieces[size_t(rigid.piece)].moves_with = sources[size_t(rigid.bone)].name;
    stage("prune");
    r.timings_ms["total"] = ms_since(start);
    report_progress(options, 1.0f);
    return out;
}

}  // namespace rs
