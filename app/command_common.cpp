#include "app/command_common.h"

#include "core/base/input_error.h"
#include "core/rig/skeleton.h"

#include <cstdio>

namespace rs {

const std::set<std::string> kOpenOptions = {"--template", "--widgets", "--front", "--up"};

std::set<std::string> with_open_options(std::set<std::string> extra) {
    extra.insert(kOpenOptions.begin(), kOpenOptions.end());
    return extra;
}

int report_error(const std::exception& e) {
    std::fprintf(stderr, "rigstudio: %s\n", e.what());
    return 1;
}

int run_reporting_errors(const std::string& input, const std::function<void()>& work) {
    try {
        work();
    } catch (const BuildError& e) {
        std::fprintf(stderr, "rigstudio: %s: %s\n", input.c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

OpenOptions open_options_from(const Args& args) {
    OpenOptions o;
    if (args.has("--template")) o.template_name = args.get("--template");
    if (args.has("--front") || args.has("--up")) o.axes = Axes{args.get("--front", "+Z"), args.get("--up", "+Y")};
    o.widgets_file = args.get("--widgets");
    o.fit = !args.has("--no-fit");
    return o;
}

void print_fit_notes(const FitReport& fit) {
    for (const std::string& n : fit.notes) std::printf("fit: %s\n", n.c_str());
}

std::string input_file(const Args& args) {
    if (args.positional.size() > 1) throw UsageError("expected one FILE, got " + std::to_string(args.positional.size()));
    return args.positional.empty() ? bundled_sample("quadruped") : args.positional[0];
}

}  // namespace rs
