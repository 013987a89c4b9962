// Renaming and duplicating clips (the "animation" section of document.h; adding, removing and
// the range and fps are in document_anim.cpp), and the names' rules (document_clips.h).
#include "core/document/document_clips.h"

#include "core/document/document.h"

#include <algorithm>
#include <utility>

namespace rs {

std::string clip_name_problem(const std::vector<Clip>& clips, const std::string& name, int index) {
    if (name.find_first_not_of(" \t") == std::string::npos) return "a clip needs a name";
    if (name == "all") return "'all' means every clip on the command line (--clips all); choose another name";
    if (name.find(',') != std::string::npos) return "a clip name cannot hold a comma (--clips takes NAME,NAME)";
    for (int i = 0; i < int(clips.size()); ++i)
        if (i != index && clips[i].name == name) return "there is already a clip named '" + name + "'";
    return "";
}

std::string copy_clip_name(const std::vector<Clip>& clips, const std::string& name) {
    const std::string base = name + " copy";
    std::string copy = base;
    for (int n = 2; !clip_name_problem(clips, copy).empty(); ++n) copy = base + " " + std::to_string(n);
    return copy;
}

std::string Document::clip_name_problem(const std::string& name, int index) const {
    return rs::clip_name_problem(scene_.project.clips, name, index);
}

bool Document::rename_clip(int index, const std::string& name) {
    std::vector<Clip>& clips = scene_.project.clips;
    if (index < 0 || index >= int(clips.size())) return false;
    if (clips[index].name == name) return true;
    if (const std::string problem = clip_name_problem(name, index); !problem.empty()) {
        report("Rename clip: " + problem, true);
        return false;
    }
    const KeyState before = key_start();
    const std::string old = std::exchange(clips[index].name, name);
    key_edit(before, "Renamed the clip '" + old + "' to '" + name + "'");
    return true;
}

bool Document::duplicate_clip(int index) {
    std::vector<Clip>& clips = scene_.project.clips;
    if (index < 0 || index >= int(clips.size())) return false;
    const std::string name = copy_clip_name(clips, clips[index].name);
    const KeyState before = key_start();
    Clip copy = clips[index];
    copy.name = name;
    clips.insert(clips.begin() + index + 1, std::move(copy));
    anim_.clip = index + 1;
    key_edit(before, "Duplicated the clip '" + clips[index].name + "' as '" + name + "'");
    set_frame(std::clamp(anim_.frame, float(clips[index + 1].start), float(clips[index + 1].end)));
    return true;
}

}  // namespace rs
