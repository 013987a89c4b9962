// Old projects opened as they were saved: what a format version's defaults meant, written in
// where a newer RigStudio's defaults differ.
#pragma once
#include "core/project/project.h"

namespace rs {

// Format 1 was saved when a hind leg's hockSpring defaulted to 28%; it now defaults to 100%. A
// pose keeps only what differs from the default, so a format-1 pose without the attribute
// meant 28: the project's pose, each library pose and each clip that animates a hind leg's IK
// control get hockSpring 28 on that control (a clip, as one stepped key at its start), unless
// they set it themselves.
void upgrade_project(Project& project, int format_version);

}  // namespace rs
