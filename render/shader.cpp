#include "render/shader.h"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <utility>

namespace rs {

namespace {
GLuint compile(GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(std::string("shader compile error: ") + log);
    }
    return s;
}
}  // namespace

ShaderProgram::ShaderProgram(const char* vertex_src, const char* fragment_src) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src), fs = compile(GL_FRAGMENT_SHADER, fragment_src);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(program_, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader link error: ") + log);
    }
}

ShaderProgram::~ShaderProgram() {
    if (program_) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept : program_(std::exchange(o.program_, 0)) {}
ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
    std::swap(program_, o.program_);
    return *this;
}

void ShaderProgram::set(GLint loc, const glm::mat4& m) const { glUniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(m)); }
void ShaderProgram::set(GLint loc, const glm::vec4& v) const { glUniform4fv(loc, 1, glm::value_ptr(v)); }
void ShaderProgram::set(GLint loc, const glm::vec3& v) const { glUniform3fv(loc, 1, glm::value_ptr(v)); }

}  // namespace rs
