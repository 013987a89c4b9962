#include "app/command_widgets.h"

#include "app/command_common.h"
#include "core/project/scene.h"
#include "core/widgets/widgets_file.h"

#include <cstdio>

namespace rs {

int command_widgets(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--out"}), {"--no-fit"});
    if (args.positional.size() != 1) throw UsageError("widgets needs one FILE");
    if (!args.has("--out")) throw UsageError("widgets needs --out WIDGETS.json");
    try {
        const Scene scene = open_scene(args.positional[0], open_options_from(args));
        print_fit_notes(scene.fit);
        save_widgets_file(scene.project.widgets, scene.project.template_name, args.get("--out"));
        std::printf("wrote %zu widgets (%s) to %s\n", scene.project.widgets.size(), scene.project.template_name.c_str(),
                    args.get("--out").c_str());
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

}  // namespace rs
