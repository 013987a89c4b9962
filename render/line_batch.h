// Coloured line segments gathered on the CPU and drawn in one call (grid, rings, links).
// The vertex buffer is reused frame to frame; it only grows.
#pragma once
#include "render/gl.h"

#include <glm/glm.hpp>
#include <vector>

namespace rs {

class LineBatch {
public:
    ~LineBatch();
    void clear() { vertices_.clear(); }
    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color);
    // A circle of `radius` around `center` in the plane spanned by unit vectors u and v.
    void add_circle(const glm::vec3& center, const glm::vec3& u, const glm::vec3& v, float radius,
                    const glm::vec4& color, int segments = 32);
    void draw();  // uploads and draws with the bound line program

private:
    struct Vertex {
        glm::vec3 position;
        glm::vec4 color;
    };
    std::vector<Vertex> vertices_;
    GLuint vao_ = 0, vbo_ = 0;
    size_t capacity_ = 0;
};

}  // namespace rs
