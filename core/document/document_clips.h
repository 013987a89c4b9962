// Clip names as plain functions of the project's clips (the Document's rename and duplicate
// are in document_clips.cpp). Names are what the command line and the export choose clips by,
// so they stay unique and usable there.
#pragma once
#include "core/anim/clip.h"

#include <string>
#include <vector>

namespace rs {

// Why `name` cannot name clip `index` (-1: a new clip): empty or blank, "all" (the command
// line's word for every clip), a comma (--clips takes NAME,NAME), or another clip's name.
// "" when it can.
std::string clip_name_problem(const std::vector<Clip>& clips, const std::string& name, int index = -1);

// "NAME copy", then "NAME copy 2", "NAME copy 3"... whichever is free first.
std::string copy_clip_name(const std::vector<Clip>& clips, const std::string& name);

}  // namespace rs
