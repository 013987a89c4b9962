#include "render/gpu_mesh.h"

#include <algorithm>
#include <cmath>

namespace rs {

GpuMesh::~GpuMesh() {
    if (vao_) {
        glDeleteVertexArrays(1, &vao_);
        glDeleteBuffers(2, vbo_);
        glDeleteBuffers(1, &ebo_);
        glDeleteBuffers(2, skin_vbo_);
        glDeleteBuffers(1, &heat_vbo_);
        glDeleteBuffers(1, &uv_vbo_);
    }
}

void GpuMesh::upload_skin(const SkinWeights& w) {
    if (!vao_) return;
    const size_t n = w.vertex_count();
    std::vector<uint16_t> joints(n * 4, 0);
    std::vector<float> weights(n * 4, 0.0f);
    for (size_t v = 0; v < n; ++v)
        for (int i = 0; i < 4 && i < w.slots; ++i) {
            joints[v * 4 + i] = w.bones[v * w.slots + i];
            weights[v * 4 + i] = w.weights[v * w.slots + i];
        }
    if (!skin_vbo_[0]) glGenBuffers(2, skin_vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, skin_vbo_[0]);
    glBufferData(GL_ARRAY_BUFFER, joints.size() * sizeof(uint16_t), joints.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 4, GL_UNSIGNED_SHORT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, skin_vbo_[1]);
    glBufferData(GL_ARRAY_BUFFER, weights.size() * sizeof(float), weights.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    skinned_ = true;
}

void GpuMesh::update_vertices(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals) {
    if (!vao_) return;
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[0]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, positions.size() * sizeof(glm::vec3), positions.data());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[1]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, normals.size() * sizeof(glm::vec3), normals.data());
}

void GpuMesh::upload_heat(const std::vector<float>& heat) {
    if (!vao_) return;
    glBindVertexArray(vao_);
    if (heat.empty()) {
        glDisableVertexAttribArray(4);
        glVertexAttrib1f(4, -1.0f);  // no heat map: the shader uses the surface colour
    } else {
        if (!heat_vbo_) glGenBuffers(1, &heat_vbo_);
        glBindBuffer(GL_ARRAY_BUFFER, heat_vbo_);
        glBufferData(GL_ARRAY_BUFFER, heat.size() * sizeof(float), heat.data(), GL_DYNAMIC_DRAW);
        glEnableVertexAttribArray(4);
        glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    glBindVertexArray(0);
}

void GpuMesh::upload_uvs(const std::vector<glm::vec2>& uvs) {
    if (!vao_) return;
    glBindVertexArray(vao_);
    if (uvs.empty() || uvs.size() != size_t(vertices_)) {
        glDisableVertexAttribArray(5);
        glVertexAttrib2f(5, 0.0f, 0.0f);
    } else {
        if (!uv_vbo_) glGenBuffers(1, &uv_vbo_);
        glBindBuffer(GL_ARRAY_BUFFER, uv_vbo_);
        glBufferData(GL_ARRAY_BUFFER, uvs.size() * sizeof(glm::vec2), uvs.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(5);
        glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    }
    glBindVertexArray(0);
}

void GpuMesh::upload(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                     const std::vector<uint32_t>& indices) {
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(2, vbo_);
        glGenBuffers(1, &ebo_);
    }
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[0]);
    glBufferData(GL_ARRAY_BUFFER, positions.size() * sizeof(glm::vec3), positions.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[1]);
    glBufferData(GL_ARRAY_BUFFER, normals.size() * sizeof(glm::vec3), normals.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(uint32_t), indices.data(), GL_STATIC_DRAW);
    glVertexAttrib1f(4, -1.0f);  // no heat map until one is uploaded
    glDisableVertexAttribArray(5);  // no texture coordinates until uploaded
    glBindVertexArray(0);
    count_ = GLsizei(indices.size());
    vertices_ = GLsizei(positions.size());
    skinned_ = false;
}

void GpuMesh::draw() const {
    if (!count_) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void GpuMesh::draw_range(uint32_t first_index, uint32_t index_count) const {
    if (first_index >= uint32_t(count_)) return;
    const GLsizei n = GLsizei(std::min<uint32_t>(index_count, uint32_t(count_) - first_index));
    if (!n) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, reinterpret_cast<const void*>(size_t(first_index) * sizeof(uint32_t)));
    glBindVertexArray(0);
}

void make_sphere(int rings, int segments, std::vector<glm::vec3>& positions, std::vector<uint32_t>& indices) {
    positions.clear();
    indices.clear();
    for (int r = 0; r <= rings; ++r) {
        const float theta = float(M_PI) * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * float(M_PI) * s / segments;
            positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        }
    }
    const int row = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * row + s, b = a + row;
            indices.insert(indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
}

}  // namespace rs
