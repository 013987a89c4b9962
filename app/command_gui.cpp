#include "app/command_gui.h"

#include "app/command_common.h"
#include "ui/app_window.h"

namespace rs {

int command_gui(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--size"}), {});
    GuiOptions gui;
    gui.file = input_file(args);
    gui.open = open_options_from(args);
    if (args.has("--size")) parse_size(args.get("--size"), gui.width, gui.height);
    return run_gui(gui);
}

}  // namespace rs
