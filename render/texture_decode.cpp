#include "render/texture_decode.h"

#include <stb_image.h>

#include <climits>
#include <memory>

namespace rs {

std::optional<DecodedTexture> decode_texture(const Texture& texture, int max_side, std::string& problem) {
    const std::vector<uint8_t>& bytes = texture.encoded;
    if (bytes.empty()) {
        problem = "has no image data";
        return std::nullopt;
    }
    if (bytes.size() > size_t(INT_MAX)) {
        problem = "is larger than 2 GiB";
        return std::nullopt;
    }
    // The header first: a file claiming 100000x100000 pixels is refused before anything is allocated.
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels)) {
        problem = std::string("cannot be decoded (") + stbi_failure_reason() + ")";
        return std::nullopt;
    }
    if (w <= 0 || h <= 0) {
        problem = "is " + std::to_string(w) + "x" + std::to_string(h) + " pixels";
        return std::nullopt;
    }
    if (w > max_side || h > max_side) {
        problem = "is " + std::to_string(w) + "x" + std::to_string(h) + " pixels, more than " +
                  std::to_string(max_side) + " on a side";
        return std::nullopt;
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4), stbi_image_free);
    if (!pixels) {  // a valid header over truncated or corrupt data
        problem = std::string("cannot be decoded (") + stbi_failure_reason() + ")";
        return std::nullopt;
    }
    DecodedTexture out{w, h, {}};
    out.rgba.assign(pixels.get(), pixels.get() + size_t(w) * size_t(h) * 4);
    return out;
}

}  // namespace rs
