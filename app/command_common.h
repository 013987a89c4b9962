// What every command-line command shares: the options that open a mesh, the input file, and
// turning errors into one line and an exit status (0 success, 1 bad input, 2 bad usage).
#pragma once
#include "app/args.h"
#include "core/project/scene.h"

#include <functional>
#include <string>
#include <vector>

namespace rs {

// Options shared by every command that opens a mesh: --template, --widgets, --front, --up
// (and the switch --no-fit, which commands accepting it list themselves).
extern const std::set<std::string> kOpenOptions;

OpenOptions open_options_from(const Args& args);
std::set<std::string> with_open_options(std::set<std::string> extra);  // extra + kOpenOptions

// Prints "rigstudio: WHAT" on stderr and returns 1.
int report_error(const std::exception& e);

// Runs a command's work: any error becomes one line on stderr and exit status 1 (a build
// error is prefixed with the input file, as every other error names its file); else 0.
int run_reporting_errors(const std::string& input, const std::function<void()>& work);

// The first positional argument, or the bundled quadruped sample when there is none.
std::string input_file(const Args& args);

// One line per fit note ("fit: ..."), on stdout: why the fit was skipped, what was added.
void print_fit_notes(const FitReport& fit);

}  // namespace rs
