#include "render/gl_context.h"

#include <GLFW/glfw3.h>

#include <stdexcept>

namespace rs {

namespace {
std::string last_glfw_error;
void on_glfw_error(int, const char* description) { last_glfw_error = description; }
}  // namespace

GLFWwindow* create_gl_window(int width, int height, const std::string& title, bool visible) {
    static bool initialised = false;
    if (!initialised) {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) throw std::runtime_error("cannot open a display (" + last_glfw_error + "); is DISPLAY set?");
        initialised = true;
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, visible ? 4 : 0);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot create an OpenGL 3.3 window (" + last_glfw_error + ")");
    glfwMakeContextCurrent(window);
    return window;
}

}  // namespace rs
