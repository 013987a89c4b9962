#include "app/args.h"

#include <cstdio>

namespace rs {

std::string Args::get(const std::string& name, const std::string& fallback) const {
    const auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
}

Args parse_args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
                const std::set<std::string>& switches) {
    Args args;
    for (size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            args.positional.push_back(a);
        } else if (valued.count(a)) {
            if (i + 1 >= argv.size()) throw UsageError("option " + a + " needs a value");
            args.options[a] = argv[++i];
        } else if (switches.count(a)) {
            args.flags.insert(a);
        } else {
            throw UsageError("unknown option " + a);
        }
    }
    return args;
}

void parse_size(const std::string& text, int& width, int& height) {
    char x = 0;
    int w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
        w > 8192 || h > 8192)
        throw UsageError("--size must be WIDTHxHEIGHT between 16 and 8192, e.g. 1280x720 (got '" + text + "')");
    width = w;
    height = h;
}

}  // namespace rs
