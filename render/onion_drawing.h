// The onion skin's ghosts as the renderer draws them: before the current frame reddish, after
// it greenish (as Blender's and Maya's ghosts), fainter the farther they are.
#pragma once
#include "core/document/onion_skin.h"
#include "render/scene_renderer.h"

#include <vector>

namespace rs {

glm::vec4 onion_tint(int offset, int count);  // offset -k or +k of count ghosts on that side

std::vector<GhostDraw> ghost_draws(const std::vector<OnionGhost>& ghosts, const OnionSettings& settings);

}  // namespace rs
