// A small command-line parser: positional arguments, --key VALUE options and --flags, each
// checked against what the command accepts (anything else is a usage error, exit status 2).
#pragma once
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::set<std::string> flags;

    bool has(const std::string& name) const { return options.count(name) || flags.count(name); }
    std::string get(const std::string& name, const std::string& fallback = "") const;
};

// `valued` lists options taking a value ("--out"), `switches` options without ("--rest").
Args parse_args(const std::vector<std::string>& argv, const std::set<std::string>& valued,
                const std::set<std::string>& switches);

// "1280x720" -> (1280, 720); throws UsageError.
void parse_size(const std::string& text, int& width, int& height);

}  // namespace rs
