// Running one input file through the loader that reads its format, as the app and the command
// line do. Returns normally when the file was read; throws what the loader throws.
#pragma once
#include "fuzz/seed_corpus.h"

#include <string>

namespace rs::fuzz {

// What a read produced, to tell "read" from "refused" in the campaign's counts.
struct ReadSummary {
    size_t items = 0;  // vertices, widgets, controls, joints, weighted vertices
};

ReadSummary read_input(const std::string& path, Target target, const FuzzContext& context);

}  // namespace rs::fuzz
