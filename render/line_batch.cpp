#include "render/line_batch.h"

#include <cmath>

namespace rs {

LineBatch::~LineBatch() {
    if (vao_) {
        glDeleteVertexArrays(1, &vao_);
        glDeleteBuffers(1, &vbo_);
    }
}

void LineBatch::add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color) {
    vertices_.push_back({a, color});
    vertices_.push_back({b, color});
}

void LineBatch::add_circle(const glm::vec3& c, const glm::vec3& u, const glm::vec3& v, float radius,
                           const glm::vec4& color, int segments) {
    for (int i = 0; i < segments; ++i) {
        const float a0 = 2.0f * float(M_PI) * i / segments, a1 = 2.0f * float(M_PI) * (i + 1) / segments;
        add(c + radius * (std::cos(a0) * u + std::sin(a0) * v), c + radius * (std::cos(a1) * u + std::sin(a1) * v), color);
    }
}

void LineBatch::draw() {
    if (vertices_.empty()) return;
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &vbo_);
        glBindVertexArray(vao_);
        glBindBuffer(GL_ARRAY_BUFFER, vbo_);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(sizeof(glm::vec3)));
    }
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const size_t bytes = vertices_.size() * sizeof(Vertex);
    if (bytes > capacity_) {
        capacity_ = bytes * 2;
        glBufferData(GL_ARRAY_BUFFER, capacity_, nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, vertices_.data());
    glDrawArrays(GL_LINES, 0, GLsizei(vertices_.size()));
    glBindVertexArray(0);
}

}  // namespace rs
