#include "core/io/off_load.h"

#include "core/base/input_error.h"
#include "core/io/text_scan.h"

#include <vector>

namespace rs {

namespace {

// The next line that holds data: comments cut, blank lines skipped.
bool data_line(TextScan& scan, std::string_view& line) {
    while (scan.next_line(line)) {
        line = line.substr(0, line.find('#'));
        std::string_view probe = line;
        if (!pop_token(probe).empty()) return true;
    }
    return false;
}

bool ends_with(std::string_view s, std::string_view tail) { return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail; }

}  // namespace

Mesh read_off(std::string_view text, const std::string& path) {
    TextScan scan(text, path);
    std::string_view line;
    if (!data_line(scan, line)) throw InputError(path, "not an OFF file (no 'OFF' header)");
    std::string_view rest = line;
    const std::string_view magic = pop_token(rest);
    if (!ends_with(magic, "OFF") || magic.find_first_not_of("STCN") < magic.size() - 3)
        throw InputError(path, magic.find("OFF") != std::string_view::npos ? "line " + std::to_string(scan.line()) +
                                   ": OFF variant '" + std::string(magic.substr(0, 16)) + "' is not supported (OFF, COFF, NOFF, STOFF are)"
                                                                               : std::string("not an OFF file (no 'OFF' header)"));
    std::string_view after = rest;
    const std::string_view next = pop_token(after);
    if (next == "BINARY") scan.fail("binary OFF is not supported");
    if (next.empty() && !data_line(scan, rest)) throw InputError(path, "the vertex and face counts are missing");
    // A vertex line or a face line holds at least two bytes: no count can be larger.
    const int64_t limit = int64_t(scan.remaining() / 2 + 1);
    const int64_t nv = scan.to_int(pop_token(rest), 0, limit, "vertex count");
    const int64_t nf = scan.to_int(pop_token(rest), 0, limit - nv, "face count");

    Mesh mesh;
    mesh.positions.reserve(size_t(nv));
    for (int64_t v = 0; v < nv; ++v) {
        if (!data_line(scan, line)) throw InputError(path, "the file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
        glm::vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = scan.to_float(pop_token(line), "vertex coordinate");
        mesh.positions.push_back(p);
    }
    std::vector<uint32_t> corners;
    for (int64_t f = 0; f < nf; ++f) {
        if (!data_line(scan, line)) throw InputError(path, "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
        const int64_t n = scan.to_int(pop_token(line), 0, int64_t(line.size()), "face size");
        if (n < 3) scan.fail("a face needs at least 3 vertices, this one has " + std::to_string(n));
        corners.clear();
        for (int64_t i = 0; i < n; ++i) corners.push_back(uint32_t(scan.to_int(pop_token(line), 0, nv - 1, "vertex index")));
        for (size_t c = 1; c + 1 < corners.size(); ++c) {  // a fan; degenerate triangles are dropped
            const uint32_t a = corners[0], b = corners[c], d = corners[c + 1];
            if (a != b && b != d && a != d) mesh.indices.insert(mesh.indices.end(), {a, b, d});
        }
    }
    return mesh;
}

}  // namespace rs
