#include "render/onion_drawing.h"

#include <algorithm>
#include <cstdlib>

namespace rs {

glm::vec4 onion_tint(int offset, int count) {
    const glm::vec3 before(0.95f, 0.30f, 0.25f), after(0.30f, 0.90f, 0.35f);
    // The nearest ghost at 0.5 opacity, the farthest at 0.3: the eye reads the direction of travel.
    const float t = count > 1 ? float(std::abs(offset) - 1) / float(count - 1) : 0.0f;
    return glm::vec4(offset < 0 ? before : after, 0.5f - 0.2f * t);
}

std::vector<GhostDraw> ghost_draws(const std::vector<OnionGhost>& ghosts, const OnionSettings& settings) {
    std::vector<GhostDraw> out;
    for (const OnionGhost& g : ghosts)
        out.push_back({g.skin_matrices, onion_tint(g.offset, g.offset < 0 ? settings.before : settings.after)});
    return out;
}

}  // namespace rs
