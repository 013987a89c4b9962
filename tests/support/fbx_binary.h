// The hand-written FBX quad of exchange_samples.h in binary FBX 7.4, the form most FBX files come
// in (Assimp 5.2's own FBX writer cannot make the seed: it writes 7.5 records its reader then
// refuses, "block offset is out of range"). Binary FBX: a 27-byte header, then node records
// (end offset, property count, property bytes, name, properties, nested records closed by a
// 13-byte null record), the top level closed by a null record too.
#pragma once
#include "support/exchange_samples.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace rs::test {

struct FbxNode {
    std::string name;
    std::string properties;  // encoded, see the helpers below
    int property_count = 0;
    std::vector<FbxNode> children;

    template <class T>
    static std::string raw(T v) {
        std::string s(sizeof v, '\0');
        std::memcpy(s.data(), &v, sizeof v);
        return s;
    }
    FbxNode& i32(int32_t v) { return add('I' + raw(v)); }
    FbxNode& i64(int64_t v) { return add('L' + raw(v)); }
    FbxNode& f64(double v) { return add('D' + raw(v)); }
    FbxNode& str(const std::string& v) { return add('S' + raw(uint32_t(v.size())) + v); }
    template <class T>
    FbxNode& array(char type, const std::vector<T>& v) {  // uncompressed (encoding 0)
        std::string s = type + raw(uint32_t(v.size())) + raw(uint32_t(0)) + raw(uint32_t(v.size() * sizeof(T)));
        for (T x : v) s += raw(x);
        return add(s);
    }
    FbxNode& child(FbxNode c) {
        children.push_back(std::move(c));
        return *this;
    }

    // The record at file offset `at`.
    std::string encode(size_t at) const {
        std::string body = std::string(1, char(name.size())) + name + properties;
        std::string nested;
        for (const FbxNode& c : children) nested += c.encode(at + 12 + body.size() + nested.size());
        if (!children.empty()) nested += std::string(13, '\0');
        const size_t end = at + 12 + body.size() + nested.size();
        return raw(uint32_t(end)) + raw(uint32_t(property_count)) + raw(uint32_t(properties.size())) + body + nested;
    }

private:
    FbxNode& add(const std::string& encoded) {
        properties += encoded;
        ++property_count;
        return *this;
    }
};

inline FbxNode fbx_node(const std::string& name) {
    FbxNode node;
    node.name = name;
    return node;
}

inline std::string fbx_quad_binary(const FbxGlobals& g) {
    const auto p_int = [](const char* key, int v) { return fbx_node("P").str(key).str("int").str("Integer").str("").i32(v); };
    FbxNode settings = fbx_node("Properties70");
    settings.child(p_int("UpAxis", g.up)).child(p_int("UpAxisSign", g.up_sign)).child(p_int("FrontAxis", g.front));
    settings.child(p_int("FrontAxisSign", g.front_sign)).child(p_int("CoordAxis", g.coord)).child(p_int("CoordAxisSign", g.coord_sign));
    settings.child(fbx_node("P").str("UnitScaleFactor").str("double").str("Number").str("").f64(g.unit_cm));
    const std::string cls("\0\x01", 2);  // binary names are "name\0\1Class"
    FbxNode geometry = fbx_node("Geometry").i64(1000).str("quad" + cls + "Geometry").str("Mesh");
    geometry.child(fbx_node("Vertices").array<double>('d', {0, 0, 0, 10, 0, 0, 10, 0, 20, 0, 0, 20}));
    geometry.child(fbx_node("PolygonVertexIndex").array<int32_t>('i', {0, 1, 2, -4}));
    geometry.child(fbx_node("GeometryVersion").i32(124));
    FbxNode model = fbx_node("Model").i64(2000).str("quad" + cls + "Model").str("Mesh");
    model.child(fbx_node("Version").i32(232));
    model.child(fbx_node("Properties70").child(
        fbx_node("P").str("Lcl Translation").str("Lcl Translation").str("").str("A").f64(0).f64(0).f64(5)));
    const std::vector<FbxNode> top = {
        fbx_node("FBXHeaderExtension").child(fbx_node("FBXHeaderVersion").i32(1003)).child(fbx_node("FBXVersion").i32(7400)),
        fbx_node("GlobalSettings").child(fbx_node("Version").i32(1000)).child(settings),
        fbx_node("Objects").child(geometry).child(model),
        fbx_node("Connections").child(fbx_node("C").str("OO").i64(2000).i64(0)).child(fbx_node("C").str("OO").i64(1000).i64(2000)),
    };
    std::string file = std::string("Kaydara FBX Binary  \0\x1a\0", 23) + FbxNode::raw(uint32_t(7400));
    for (const FbxNode& n : top) file += n.encode(file.size());
    return file + std::string(13, '\0');
}

}  // namespace rs::test
