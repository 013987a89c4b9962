// Creating an OpenGL 3.3 core context with GLFW: a visible window for the app, or a hidden
// one for off-screen rendering (works under Xvfb with Mesa's software renderer).
#pragma once
#include <string>

struct GLFWwindow;

namespace rs {

// Initialises GLFW once and creates a window with a current 3.3 core context.
// Throws std::runtime_error with a one-line reason (no display, no GL 3.3).
GLFWwindow* create_gl_window(int width, int height, const std::string& title, bool visible);

}  // namespace rs
