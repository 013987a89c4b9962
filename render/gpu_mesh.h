// A triangle mesh on the GPU (positions and normals, 32-bit indices).
#pragma once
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
    void draw() const;
    bool empty() const { return count_ == 0; }

private:
    GLuint vao_ = 0, vbo_[2] = {0, 0}, ebo_ = 0;
    GLsizei count_ = 0;
};

// Unit sphere (radius 1) for the widget guides.
void make_sphere(int rings, int segments, std::vector<glm::vec3>& positions, std::vector<uint32_t>& indices);

}  // namespace rs
