// The onion skin: ghosts of the mesh a few frames before and after the current one, as the
// skinning matrices of those frames (the renderer draws the mesh again with each, tinted).
// Playback moves the current frame but not the keys, so the ghosts' frames are cached by the
// document's animation revision: stepping on one frame evaluates only the newly shown frame.
#pragma once
#include "core/document/document.h"

#include <map>
#include <vector>

namespace rs {

struct OnionSettings {
    bool on = false;
    int before = 2, after = 2;  // ghosts on each side
    int step = 1;               // frames between ghosts
};

struct OnionGhost {
    int frame = 0;
    int offset = 0;  // -k: the k-th ghost before the current frame, +k after
    const std::vector<glm::mat4>* skin_matrices = nullptr;  // owned by the OnionSkin
};

// The frames shown: round(current) -/+ k*step for k = 1..before/after, inside the clip's range.
std::vector<OnionGhost> onion_frames(float current, int start, int end, const OnionSettings& settings);

class OnionSkin {
public:
    // The ghosts at the document's current frame (none when off, or without a rig or a clip).
    // Valid until the next call.
    const std::vector<OnionGhost>& ghosts(const Document& doc, const OnionSettings& settings);
    int evaluated() const { return evaluated_; }  // frames evaluated so far (the cache's misses)

private:
    uint64_t animation_ = ~uint64_t(0);  // the revision the cached frames were made at
    std::map<int, std::vector<glm::mat4>> frames_;
    std::vector<OnionGhost> ghosts_;
    int evaluated_ = 0;
};

}  // namespace rs
