#include "core/io/obj_load.h"

#include "core/io/text_scan.h"

#include <vector>

namespace rs {

namespace {

struct ObjReader {
    TextScan& scan;
    Mesh mesh;
    std::vector<glm::vec2> vts;
    std::vector<glm::vec3> vns;
    std::vector<int64_t> uv_of, normal_of;  // per vertex: index into vts / vns, -1 until a corner names one

    glm::vec3 three_numbers(std::string_view& rest, const char* what) {
        glm::vec3 v;
        for (int k = 0; k < 3; ++k) v[k] = scan.to_float(pop_token(rest), what);
        return v;
    }

    // An OBJ index: 1-based, or negative counting back from the last one read so far.
    int64_t resolve(std::string_view token, size_t count, const char* what) {
        const int64_t i = scan.to_int(token, -int64_t(count), int64_t(count), what);
        if (i == 0) scan.fail(std::string(what) + " 0 is not valid (OBJ indices start at 1)");
        return i > 0 ? i - 1 : int64_t(count) + i;
    }

    // "v", "v/vt", "v//vn" or "v/vt/vn".
    uint32_t corner(std::string_view token) {
        const size_t s1 = token.find('/');
        const int64_t v = resolve(token.substr(0, s1), mesh.positions.size(), "vertex index");
        if (s1 == std::string_view::npos) return uint32_t(v);
        std::string_view rest = token.substr(s1 + 1);
        const size_t s2 = rest.find('/');
        const std::string_view vt = rest.substr(0, s2);
        if (!vt.empty()) {
            const int64_t t = resolve(vt, vts.size(), "texture coordinate index");
            if (uv_of[v] < 0) uv_of[v] = t;
        }
        if (s2 != std::string_view::npos) {
            const int64_t n = resolve(rest.substr(s2 + 1), vns.size(), "normal index");
            if (normal_of[v] < 0) normal_of[v] = n;
        }
        return uint32_t(v);
    }

    void face(std::string_view rest, std::vector<uint32_t>& corners) {
        corners.clear();
        for (std::string_view t = pop_token(rest); !t.empty(); t = pop_token(rest)) corners.push_back(corner(t));
        if (corners.size() < 3) scan.fail("a face needs at least 3 vertices, this one has " + std::to_string(corners.size()));
        for (size_t k = 1; k + 1 < corners.size(); ++k) {  // a fan; degenerate triangles are dropped
            const uint32_t a = corners[0], b = corners[k], c = corners[k + 1];
            if (a == b || b == c || a == c) continue;
            mesh.indices.insert(mesh.indices.end(), {a, b, c});
        }
    }

    void attributes_per_vertex() {
        bool any_uv = false, all_normals = !mesh.positions.empty();
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            any_uv |= uv_of[v] >= 0;
            all_normals &= normal_of[v] >= 0;
        }
        if (any_uv)
            for (size_t v = 0; v < mesh.positions.size(); ++v) mesh.uvs.push_back(uv_of[v] >= 0 ? vts[uv_of[v]] : glm::vec2(0.0f));
        if (all_normals)
            for (size_t v = 0; v < mesh.positions.size(); ++v) mesh.normals.push_back(vns[normal_of[v]]);
    }
};

}  // namespace

Mesh read_obj(std::string_view text, const std::string& path) {
    TextScan scan(text, path);
    ObjReader r{scan, {}, {}, {}, {}, {}};
    std::vector<uint32_t> corners;
    std::string_view line;
    while (scan.next_line(line)) {
        std::string_view rest = line;
        const std::string_view key = pop_token(rest);
        if (key == "v") {
            r.mesh.positions.push_back(r.three_numbers(rest, "vertex coordinate"));
            r.uv_of.push_back(-1);
            r.normal_of.push_back(-1);
        } else if (key == "vt") {
            const float u = scan.to_float(pop_token(rest), "texture coordinate");
            const std::string_view vt = pop_token(rest);
            r.vts.emplace_back(u, vt.empty() ? 0.0f : scan.to_float(vt, "texture coordinate"));
        } else if (key == "vn") {
            r.vns.push_back(r.three_numbers(rest, "normal coordinate"));
        } else if (key == "f") {
            r.face(rest, corners);
        }
    }
    r.attributes_per_vertex();
    return std::move(r.mesh);
}

}  // namespace rs
