// GL textures of the pose library's PNG thumbnails for ImGui::Image, decoded once each and
// kept while their bytes stay the same (keyed by the bytes' hash).
#pragma once
#include "render/gl.h"

#include <map>
#include <string>

namespace rs {

class ThumbnailTextures {
public:
    ~ThumbnailTextures();
    GLuint texture(const std::string& png);  // 0 when empty or undecodable

private:
    std::map<size_t, GLuint> textures_;
};

}  // namespace rs
