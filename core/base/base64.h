// Base64 (RFC 4648) for binary data inside JSON files, such as pose thumbnails (PNG bytes).
#pragma once
#include <optional>
#include <string>

namespace rs {

std::string base64_encode(const std::string& bytes);
std::optional<std::string> base64_decode(const std::string& text);  // nullopt on a bad character or length

}  // namespace rs
