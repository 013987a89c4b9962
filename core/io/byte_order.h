// Reading a little- or big-endian scalar from unaligned bytes (binary PLY and STL).
#pragma once
#include <algorithm>
#include <bit>
#include <cstring>

namespace rs {

template <class T>
T load_scalar(const char* bytes, bool big_endian) {
    char b[sizeof(T)];
    std::memcpy(b, bytes, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

}  // namespace rs
