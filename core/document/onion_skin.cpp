#include "core/document/onion_skin.h"

#include <algorithm>
#include <cmath>

namespace rs {

std::vector<OnionGhost> onion_frames(float current, int start, int end, const OnionSettings& s) {
    std::vector<OnionGhost> out;
    const int now = int(std::lround(current)), step = std::max(1, s.step);
    for (int k = std::max(0, s.before); k >= 1; --k)  // farthest first: drawn under the nearer ones
        if (now - k * step >= start) out.push_back({now - k * step, -k, nullptr});
    for (int k = std::max(0, s.after); k >= 1; --k)
        if (now + k * step <= end) out.push_back({now + k * step, k, nullptr});
    return out;
}

const std::vector<OnionGhost>& OnionSkin::ghosts(const Document& doc, const OnionSettings& settings) {
    ghosts_.clear();
    const Clip* clip = doc.clip();
    if (!settings.on || !doc.rig() || !clip) return ghosts_;
    if (doc.revisions().animation != animation_) {  // other keys, pose or rig: every frame again
        frames_.clear();
        animation_ = doc.revisions().animation;
    }
    ghosts_ = onion_frames(doc.current_frame(), clip->start, clip->end, settings);
    for (OnionGhost& g : ghosts_) {
        auto it = frames_.find(g.frame);
        if (it == frames_.end()) {
            it = frames_.emplace(g.frame, doc.skin_matrices_at(float(g.frame))).first;
            ++evaluated_;
        }
        g.skin_matrices = &it->second;
    }
    // Keep the cache to what a long clip's playback can reuse: the frames near the current one.
    const int now = int(std::lround(doc.current_frame()));
    const int reach = (std::max(settings.before, settings.after) + 1) * std::max(1, settings.step);
    for (auto it = frames_.begin(); it != frames_.end();)
        it = std::abs(it->first - now) > reach && frames_.size() > 64 ? frames_.erase(it) : std::next(it);
    return ghosts_;
}

}  // namespace rs
