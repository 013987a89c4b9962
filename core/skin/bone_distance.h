// Distances from mesh vertices to bones, which bone each vertex "sees" (the heat sources of
// Baran and Popovic 2007, section 4), and the bone segments used as sources.
#pragma once
#include "core/geom/bvh.h"
#include "core/geom/inside_mesh.h"
#include "core/skin/skin_weights.h"

#include <glm/glm.hpp>

#include <array>
#include <atomic>
#include <span>
#include <vector>

namespace rs {

// The point of segment [a, b] nearest p, its distance, and its parameter. A zero-length
// segment is its point.
struct SegmentPoint {
    glm::vec3 closest{0.0f};
    float distance = 0.0f;
    float t = 0.0f;  // closest = a + t (b - a), t in [0, 1]
};
SegmentPoint point_segment_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b);

// The bones as heat sources: the same segments, treated where they are not where the flesh
// is (each treatment goes to `treated`, for the report):
//  * A leaf bone (no bone starts at its tail) lying mostly outside the mesh is re-aimed
//    through it. Importers guess the tail of a leaf bone by extending its parent (a shin
//    ending in a separate foot bone, a toe, an ear tip), and such a tail often points out of
//    the body: the bone would heat nothing of the limb it moves. Re-aimed bones keep their
//    head and length (at most 90% of the run through the mesh) and turn to the direction,
//    among 800 mirror-symmetric ones, that maximises run(d) * (1 + cos(d, original)) / 2,
//    run(d) being the distance from the head to the surface along d; directions back along
//    the parent bone (within 60 degrees) are excluded, and a bone on the x = 0 mirror plane
//    keeps to it. A bone whose head is outside the mesh is left alone.
//  * With params.leaf_stops_at_heads, the re-aimed leaf then ends where it comes nearer
//    another deform bone's head than its own head (a shin re-aimed into a paw whose own bone,
//    hung from the root, starts at the toe).
//  * With params.drop_outside_parents, a bone with children that starts outside the mesh and
//    enters it late (a root from the ground up into the belly) is no source at all.
// Bones of zero length are points; bones on one spot tie and share (VertexSources).
// `surface` is the mesh's triangles, `inside` its point-in-mesh test. Shapes: one per bone.
std::vector<Bone> source_bones(const std::vector<Bone>& bones, const TriangleBvh& surface, const InsideMesh& inside,
                               const WeightParams& params = {}, std::vector<BoneTreatment>* treated = nullptr);

// The source bones' segments for the distances: every source bone's own segment first
// (segment i is bone i), then branches (WeightParams::branches): segments from a deform bone's
// head to a deform child's head that is not at its tail, when that head is nearer this bone
// than any other bone outside the child's own chain (the child starts in this bone's flesh).
// owner[s] is segment s's bone.
struct SourceSegments {
    std::vector<Bone> segments;
    std::vector<uint16_t> owner;
};
// Each branch goes to `treated`, for the report.
SourceSegments source_segments(const std::vector<Bone>& sources, Branches branches, std::vector<BoneTreatment>* treated = nullptr);

// What one vertex gets from its bones: the bones heating it (Baran's p_j = 1/count for each,
// so on a mirror plane the left and right bones share it) and the distance for H = c / d^2.
struct VertexSources {
    static constexpr int kMaxTied = 4;
    float distance = 0.0f;                   // to the source bones (true, not biased)
    std::array<uint16_t, kMaxTied> bones{};  // indices into the bone list
    uint8_t count = 0;                       // 0: the vertex sees no source
};

struct SourceOptions {
    float tie = 1e-4f;          // bones within (1 + tie) of the nearest one are tied
    float start_offset = 0.0f;  // rays start this far inside (against the normal)
    float min_distance = 0.0f;  // distances are clamped up to this (a vertex on a bone)
    // Blender's normal bias, softened: distances are ranked as d / (1 - b + b (cos + 1) / 2),
    // cos between the vertex normal and the direction from the bone to the vertex. A bone the
    // vertex faces (across a gap, or an ear bone seen from the scalp beside it) ranks farther
    // than one behind its surface. b = 1 is Blender's; b is WeightParams::normal_bias.
    float normal_bias = WeightParams{}.normal_bias;
};

// For each vertex v in `query` (indices into positions, normals and the occluders' vertices):
// the nearest deform bones (ranked with the normal bias; ties shared) if v sees them, i.e.
// the segment from v - start_offset * normal to the bone's closest point crosses no triangle
// of `occluders` other than those using v (its far end shortened by 1e-4 of its length, so a
// bone lying on the surface counts). When the nearest bone is hidden the vertex gets no
// source (count 0) rather than a farther visible bone: it then takes its heat from its
// neighbours, which is what an armpit or the inside of a thigh should do (this is Blender's
// rule; Baran's "nearest visible" pins such vertices to a bone across the body).
// Runs on `threads` threads and polls `cancel` (nullable).
std::vector<VertexSources> nearest_visible_bones(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                                 std::span<const uint32_t> query, const std::vector<Bone>& bones,
                                                 const TriangleBvh& occluders, const SourceOptions& options, int threads,
                                                 const std::atomic<bool>* cancel);

// The same without visibility: the nearest deform bones (ties shared).
VertexSources nearest_bones(const glm::vec3& position, const glm::vec3& normal, const std::vector<Bone>& bones,
                            const SourceOptions& options);

// Sources found over segments, turned into sources over their bones: each segment index
// becomes its owner, a bone tied with itself (two of its segments) counted once.
void segments_to_bones(std::vector<VertexSources>& sources, const std::vector<uint16_t>& owner);

}  // namespace rs
