#include "core/export/fbx_binary.h"

#include <cstring>
#include <limits>
#include <stdexcept>

namespace rs {

namespace {

constexpr size_t kNullRecord = 13;  // end offset, property count, property bytes (0) and a 0 name length

template <class T>
void put(std::string& out, T v) {  // little endian: the only byte order this code runs on (x86-64)
    char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    out.append(bytes, sizeof v);
}

void put_offset(std::string& out, size_t at, size_t value) {
    if (value > std::numeric_limits<uint32_t>::max()) throw std::length_error("more than 4 GiB, beyond FBX 7.4's 32-bit offsets");
    const uint32_t v = uint32_t(value);
    std::memcpy(out.data() + at, &v, sizeof v);
}

template <class T>
std::string array(char type, std::span<const T> v) {
    std::string s(1, type);
    put(s, uint32_t(v.size()));
    put(s, uint32_t(0));  // encoding: uncompressed
    put(s, uint32_t(v.size_bytes()));
    s.append(reinterpret_cast<const char*>(v.data()), v.size_bytes());
    return s;
}

void encode(const FbxRecord& r, std::string& out) {
    if (r.name.size() > 255) throw std::length_error("an FBX record name longer than 255 bytes");
    const size_t start = out.size();
    put(out, uint32_t(0));  // the end offset, known once the nested records are written
    put(out, r.property_count);
    put(out, uint32_t(r.properties.size()));
    out.push_back(char(r.name.size()));
    out += r.name;
    out += r.properties;
    for (const FbxRecord& c : r.children) encode(c, out);
    // The FBX SDK closes a record with nested records, and a bare one, with a null record;
    // AnimationStack and AnimationLayer always (readers of its files expect that).
    if (!r.children.empty() || r.property_count == 0 || r.name == "AnimationStack" || r.name == "AnimationLayer")
        out.append(kNullRecord, '\0');
    put_offset(out, start, out.size());
}

FbxRecord& push(FbxRecord& r, const std::string& encoded) {
    r.properties += encoded;
    ++r.property_count;
    return r;
}

template <class T>
std::string scalar(char type, T v) {
    std::string s(1, type);
    put(s, v);
    return s;
}

std::string sized(char type, const char* data, size_t size) {
    std::string s(1, type);
    put(s, uint32_t(size));
    s.append(data, size);
    return s;
}

}  // namespace

FbxRecord& FbxRecord::boolean(bool v) { return push(*this, scalar('C', uint8_t(v ? 1 : 0))); }
FbxRecord& FbxRecord::i32(int32_t v) { return push(*this, scalar('I', v)); }
FbxRecord& FbxRecord::i64(int64_t v) { return push(*this, scalar('L', v)); }
FbxRecord& FbxRecord::f64(double v) { return push(*this, scalar('D', v)); }
FbxRecord& FbxRecord::str(const std::string& v) { return push(*this, sized('S', v.data(), v.size())); }
FbxRecord& FbxRecord::raw(std::span<const uint8_t> v) { return push(*this, sized('R', reinterpret_cast<const char*>(v.data()), v.size())); }
FbxRecord& FbxRecord::f64s(std::span<const double> v) { return push(*this, array('d', v)); }
FbxRecord& FbxRecord::f32s(std::span<const float> v) { return push(*this, array('f', v)); }
FbxRecord& FbxRecord::i32s(std::span<const int32_t> v) { return push(*this, array('i', v)); }
FbxRecord& FbxRecord::i64s(std::span<const int64_t> v) { return push(*this, array('l', v)); }

FbxRecord& FbxRecord::add(FbxRecord child) {
    children.push_back(std::move(child));
    return children.back();
}

std::string fbx_object_name(const std::string& name, const std::string& cls) { return name + std::string("\0\1", 2) + cls; }

std::string encode_fbx(const std::vector<FbxRecord>& top, uint32_t version) {
    std::string out("Kaydara FBX Binary  \0\x1a\0", 23);
    put(out, version);
    for (const FbxRecord& r : top) encode(r, out);
    out.append(kNullRecord, '\0');
    // The footer as the FBX SDK writes it: a 16-byte id, 4 zero bytes, zeros up to the next
    // multiple of 16 (16 when already aligned), the version, 120 zero bytes and a fixed 16-byte
    // tail. The id goes with the fixed CreationTime and FileId of fbx_scene.cpp, a combination
    // the SDK accepts (it is what Blender writes too); readers that ignore the footer lose nothing.
    static const uint8_t footer_id[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66, 0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
    static const uint8_t tail[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e, 0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
    out.append(reinterpret_cast<const char*>(footer_id), 16);
    out.append(4, '\0');
    const size_t pad = 16 - out.size() % 16;  // 1..16
    out.append(pad, '\0');
    put(out, version);
    out.append(120, '\0');
    out.append(reinterpret_cast<const char*>(tail), 16);
    if (out.size() > std::numeric_limits<uint32_t>::max()) throw std::length_error("more than 4 GiB, beyond FBX 7.4's 32-bit offsets");
    return out;
}

}  // namespace rs
