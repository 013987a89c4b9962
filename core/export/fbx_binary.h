// Binary FBX 7.4 encoding (the record layout every FBX reader parses; Blender's and Assimp's
// readers, the FBX SDK): a 27-byte header, then records, each
//   uint32 end offset (absolute, from the start of the file), uint32 property count,
//   uint32 property bytes, uint8 name length, name, properties, nested records,
// where a record with nested records (or with neither properties nor nested records) is closed
// by a 13-byte null record, as is the top level; then the footer the FBX SDK writes. A
// property is a type code and its little-endian value: Y int16, C bool, I int32, L int64,
// F float, D double, S string and R raw bytes (uint32 length first), and arrays f d i l b
// (uint32 count, uint32 encoding 0 = uncompressed, uint32 byte length, the values).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rs {

struct FbxRecord {
    std::string name;
    std::string properties;  // encoded
    uint32_t property_count = 0;
    std::vector<FbxRecord> children;

    explicit FbxRecord(std::string record_name) : name(std::move(record_name)) {}

    FbxRecord& boolean(bool v);
    FbxRecord& i32(int32_t v);
    FbxRecord& i64(int64_t v);
    FbxRecord& f64(double v);
    FbxRecord& str(const std::string& v);
    FbxRecord& raw(std::span<const uint8_t> v);
    FbxRecord& f64s(std::span<const double> v);
    FbxRecord& f32s(std::span<const float> v);
    FbxRecord& i32s(std::span<const int32_t> v);
    FbxRecord& i64s(std::span<const int64_t> v);

    // Appends a nested record and returns it (a reference valid until the next add).
    FbxRecord& add(FbxRecord child);
    // Appends a nested record `name` with one property made by `value`; returns *this.
    template <class F>
    FbxRecord& with(const std::string& child_name, F value) {
        value(add(FbxRecord(child_name)));
        return *this;
    }
};

// An object's name as binary FBX spells it: "name\0\1Class" (ASCII FBX shows "Class::name").
std::string fbx_object_name(const std::string& name, const std::string& cls);

// The whole file: header, `top` records, the closing null record and the footer. Throws
// std::length_error past FBX 7.4's 4 GiB of 32-bit offsets.
std::string encode_fbx(const std::vector<FbxRecord>& top, uint32_t version = 7400);

}  // namespace rs
