// A triangle mesh on the GPU (positions, normals, texture coordinates, 32-bit indices).
#pragma once
#include "core/skin/skin_weights.h"
#include "render/gl.h"

#include <glm/glm.hpp>
#include <vector>

namespace rs {

class GpuMesh {
public:
    GpuMesh() = default;
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void upload(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                const std::vector<uint32_t>& indices);
    // Texture coordinates (location 5), one per vertex; empty (or a wrong count) gives every
    // vertex (0, 0).
    void upload_uvs(const std::vector<glm::vec2>& uvs);
    // Skin attributes for GPU skinning: the first four influences of each vertex (location 2:
    // joint indices, 3: weights). The shader renormalises when a mesh was weighted with 8.
    void upload_skin(const SkinWeights& weights);
    // One scalar per vertex (location 4) for the weight heat map; empty clears it.
    void upload_heat(const std::vector<float>& heat);
    bool has_skin() const { return skinned_; }
    // Replaces the vertex positions and normals (same count), for meshes skinned on the CPU.
    void update_vertices(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals);
    void draw() const;
    // A run of the index buffer (a primitive), clamped to what was uploaded.
    void draw_range(uint32_t first_index, uint32_t index_count) const;
    bool empty() const { return count_ == 0; }

private:
    GLuint vao_ = 0, vbo_[2] = {0, 0}, ebo_ = 0, skin_vbo_[2] = {0, 0}, heat_vbo_ = 0, uv_vbo_ = 0;
    bool skinned_ = false;
    GLsizei count_ = 0, vertices_ = 0;
};

// Unit sphere (radius 1) for the widget guides.
void make_sphere(int rings, int segments, std::vector<glm::vec3>& positions, std::vector<uint32_t>& indices);

}  // namespace rs
