// A linked GLSL program with cached uniform locations set by name at set-up time only.
#pragma once
#include "render/gl.h"

#include <glm/glm.hpp>
#include <string>

namespace rs {

class ShaderProgram {
public:
    ShaderProgram() = default;
    ShaderProgram(const char* vertex_src, const char* fragment_src);  // throws std::runtime_error
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ShaderProgram(ShaderProgram&& o) noexcept;
    ShaderProgram& operator=(ShaderProgram&& o) noexcept;

    void use() const { glUseProgram(program_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }
    void bind_uniform_block(const char* name, GLuint binding) const {
        const GLuint index = glGetUniformBlockIndex(program_, name);
        if (index != GL_INVALID_INDEX) glUniformBlockBinding(program_, index, binding);
    }
    void set(GLint loc, const glm::mat4& m) const;
    void set(GLint loc, const glm::vec4& v) const;
    void set(GLint loc, const glm::vec3& v) const;

private:
    GLuint program_ = 0;
};

}  // namespace rs
