// The interactive app: one window with the viewport and the panels.
#pragma once
#include "core/project/scene.h"

#include <string>

namespace rs {

struct GuiOptions {
    std::string file;  // mesh or project to open
    OpenOptions open;
    int width = 1280, height = 800;
};

// Runs until the window closes. Returns the process exit status. After the first frame it
// prints "rigstudio: ready" on stdout (scripts and GUI tests wait for it); with the
// environment variable RIGSTUDIO_TEST_HOOKS=1 it also prints every widget's window position.
int run_gui(const GuiOptions& options);

}  // namespace rs
