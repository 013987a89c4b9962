#include "core/io/stl_load.h"

#include "core/base/input_error.h"
#include "core/io/byte_order.h"
#include "core/io/text_scan.h"

#include <cstring>
#include <unordered_map>

namespace rs {

namespace {

// Corners at the same position (bit for bit, -0 as +0) share a vertex, in order of first use.
class CornerWelder {
public:
    explicit CornerWelder(Mesh& mesh) : mesh_(mesh) {}
    void add(glm::vec3 p) {
        p += glm::vec3(0.0f);
        uint64_t k[2] = {0, 0};
        std::memcpy(k, &p, sizeof p);
        const auto [it, inserted] = index_.emplace(Key{k[0], k[1]}, uint32_t(mesh_.positions.size()));
        if (inserted) mesh_.positions.push_back(p);
        mesh_.indices.push_back(it->second);
    }

private:
    struct Key {
        uint64_t a, b;
        bool operator==(const Key& o) const { return a == o.a && b == o.b; }
    };
    struct Hash {
        size_t operator()(const Key& k) const { return std::hash<uint64_t>()(k.a * 0x9E3779B97F4A7C15ull ^ k.b); }
    };
    Mesh& mesh_;
    std::unordered_map<Key, uint32_t, Hash> index_;
};

void drop_degenerate(Mesh& mesh) {
    size_t out = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (a == b || b == c || a == c) continue;
        mesh.indices[out++] = a, mesh.indices[out++] = b, mesh.indices[out++] = c;
    }
    mesh.indices.resize(out);
}

Mesh read_binary(std::string_view bytes, uint32_t triangles) {
    Mesh mesh;
    CornerWelder weld(mesh);
    mesh.indices.reserve(size_t(triangles) * 3);
    for (uint32_t t = 0; t < triangles; ++t) {
        const char* p = bytes.data() + 84 + size_t(t) * 50 + 12;  // after the facet normal
        for (int c = 0; c < 3; ++c, p += 12)
            weld.add({load_scalar<float>(p, false), load_scalar<float>(p + 4, false), load_scalar<float>(p + 8, false)});
    }
    return mesh;
}

Mesh read_ascii(std::string_view text, const std::string& path) {
    TextScan scan(text, path);
    Mesh mesh;
    CornerWelder weld(mesh);
    size_t facet_start = 0;
    bool in_facet = false;
    for (std::string_view t = scan.next_token(); !t.empty(); t = scan.next_token()) {
        if (t == "vertex") {
            if (!in_facet) scan.fail("a vertex outside a facet");
            glm::vec3 p;
            for (int k = 0; k < 3; ++k) p[k] = scan.to_float(scan.next_token(), "vertex coordinate");
            weld.add(p);
        } else if (t == "facet") {
            if (in_facet) scan.fail("a facet inside a facet (missing endfacet)");
            in_facet = true, facet_start = mesh.indices.size();
        } else if (t == "endfacet") {
            if (!in_facet || mesh.indices.size() - facet_start != 3) scan.fail("a facet needs exactly 3 vertices");
            in_facet = false;
        } else if (t == "endsolid") {
            break;
        }
    }
    if (in_facet) throw InputError(path, "the file ends inside a facet (truncated?)");
    return mesh;
}

}  // namespace

Mesh read_stl(std::string_view bytes, const std::string& path) {
    uint32_t triangles = 0;
    if (bytes.size() >= 84) triangles = load_scalar<uint32_t>(bytes.data() + 80, false);
    Mesh mesh;
    if (bytes.size() >= 84 && 84 + uint64_t(triangles) * 50 == bytes.size()) {
        mesh = read_binary(bytes, triangles);
    } else {
        std::string_view probe = bytes.substr(0, 512);
        if (pop_token(probe) != "solid") {
            if (bytes.size() < 84) throw InputError(path, "not an STL file (too short for binary, no 'solid' for ASCII)");
            throw InputError(path, "binary STL says " + std::to_string(triangles) + " triangles, which need " +
                                       std::to_string(84 + uint64_t(triangles) * 50) + " bytes, but the file has " +
                                       std::to_string(bytes.size()) + " (truncated or not an STL file)");
        }
        mesh = read_ascii(bytes, path);
    }
    drop_degenerate(mesh);
    return mesh;
}

}  // namespace rs
