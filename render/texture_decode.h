// Decoding a mesh's base-colour texture (PNG or JPEG file bytes, as a glTF carries them) to
// RGBA8 pixels for upload, refusing what would crash or exhaust memory: no bytes, bytes stb_image
// cannot read, a zero size, or more than max_side pixels on a side.
#pragma once
#include "core/mesh/mesh.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rs {

struct DecodedTexture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom, as in the file (glTF UV (0,0) is the top left)
};

// The pixels, or nullopt with `problem` set to a short reason ("cannot be decoded (bad PNG)",
// "is 0x0 pixels", "is 40000x20 pixels, more than 8192 on a side").
std::optional<DecodedTexture> decode_texture(const Texture& texture, int max_side, std::string& problem);

}  // namespace rs
