#include "core/io/ply_load.h"

#include "core/base/input_error.h"
#include "core/io/byte_order.h"
#include "core/io/text_scan.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace rs {

namespace {

enum class PlyType { none, i8, u8, i16, u16, i32, u32, f32, f64 };

PlyType parse_type(std::string_view t) {
    if (t == "char" || t == "int8") return PlyType::i8;
    if (t == "uchar" || t == "uint8") return PlyType::u8;
    if (t == "short" || t == "int16") return PlyType::i16;
    if (t == "ushort" || t == "uint16") return PlyType::u16;
    if (t == "int" || t == "int32") return PlyType::i32;
    if (t == "uint" || t == "uint32") return PlyType::u32;
    if (t == "float" || t == "float32") return PlyType::f32;
    if (t == "double" || t == "float64") return PlyType::f64;
    return PlyType::none;
}

size_t type_size(PlyType t) {
    switch (t) {
        case PlyType::i8: case PlyType::u8: return 1;
        case PlyType::i16: case PlyType::u16: return 2;
        case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
        case PlyType::f64: return 8;
        case PlyType::none: break;
    }
    return 0;
}

bool is_integer(PlyType t) { return t != PlyType::f32 && t != PlyType::f64 && t != PlyType::none; }

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::none;        // of the value, or of a list's items
    PlyType count_type = PlyType::none;  // a list's length; none for a scalar
    bool is_list() const { return count_type != PlyType::none; }
};

struct PlyElement {
    std::string name;
    int64_t count = 0;
    std::vector<PlyProperty> props;
    int find(const char* n) const {
        for (size_t i = 0; i < props.size(); ++i)
            if (props[i].name == n) return int(i);
        return -1;
    }
};

enum class PlyFormat { ascii, little_endian, big_endian };

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    size_t data_offset = 0, data_line = 1;
};

PlyProperty parse_property(std::string_view rest, const TextScan& scan) {
    PlyProperty p;
    const std::string_view t = pop_token(rest);
    if (t == "list") {
        p.count_type = parse_type(pop_token(rest));
        if (!is_integer(p.count_type)) scan.fail("a list's length type must be an integer type");
        p.type = parse_type(pop_token(rest));
    } else {
        p.type = parse_type(t);
    }
    if (p.type == PlyType::none) scan.fail("unknown property type");
    p.name = std::string(pop_token(rest));
    if (p.name.empty()) scan.fail("a property has no name");
    if (!pop_token(rest).empty()) scan.fail("unexpected text after the property's name");
    return p;
}

PlyHeader read_header(std::string_view bytes, const std::string& path) {
    TextScan scan(bytes, path);
    std::string_view line;
    if (!scan.next_line(line) || line != "ply") throw InputError(path, "not a PLY file (no 'ply' header)");
    PlyHeader h;
    bool have_format = false, ended = false;
    while (!ended && scan.next_line(line)) {
        std::string_view rest = line;
        const std::string_view key = pop_token(rest);
        if (key == "end_header") {
            ended = true;
        } else if (key == "comment" || key == "obj_info" || key.empty()) {
            continue;
        } else if (key == "format") {
            const std::string_view f = pop_token(rest);
            if (f == "ascii") h.format = PlyFormat::ascii;
            else if (f == "binary_little_endian") h.format = PlyFormat::little_endian;
            else if (f == "binary_big_endian") h.format = PlyFormat::big_endian;
            else scan.fail("unknown format (ascii, binary_little_endian or binary_big_endian)");
            if (pop_token(rest) != "1.0") scan.fail("unknown PLY version (1.0 is the only one)");
            have_format = true;
        } else if (key == "element") {
            PlyElement e;
            e.name = std::string(pop_token(rest));
            if (e.name.empty()) scan.fail("an element has no name");
            e.count = scan.to_int(pop_token(rest), 0, int64_t(bytes.size()), "element count");  // a row is at least a byte
            h.elements.push_back(std::move(e));
            continue;  // parse_property checks its own line's end
        } else if (key == "property") {
            if (h.elements.empty()) scan.fail("a property before any element");
            h.elements.back().props.push_back(parse_property(rest, scan));
            continue;
        } else {
            scan.fail("unknown header line (element, property, format, comment or end_header expected)");
        }
        if (!pop_token(rest).empty()) scan.fail("unexpected text at the end of the header line");
    }
    if (!ended) throw InputError(path, "the PLY header has no end_header (truncated or not a PLY file)");
    if (!have_format) throw InputError(path, "the PLY header has no format line");
    for (const PlyElement& e : h.elements)
        if (e.count > 0 && e.props.empty()) throw InputError(path, "element '" + e.name + "' has rows but no properties");
    h.data_offset = scan.offset();
    h.data_line = scan.line() + 1;
    return h;
}

// What the header promises must fit in the bytes after it: each row needs at least its fixed
// part (binary) or one character per property (ASCII). Checked before anything is allocated.
void check_sizes(const PlyHeader& h, size_t data_bytes, const std::string& path) {
    uint64_t need = 0;
    for (const PlyElement& e : h.elements) {
        uint64_t row = 0;
        for (const PlyProperty& p : e.props)
            row += h.format == PlyFormat::ascii ? 1 : type_size(p.is_list() ? p.count_type : p.type);
        need += row * uint64_t(e.count);  // count <= file size and row <= header size: no overflow
        if (need > data_bytes)
            throw InputError(path, "the header says " + std::to_string(e.count) + " '" + e.name + "' rows, more than the " +
                                       std::to_string(data_bytes) + " bytes of data can hold (truncated file?)");
    }
}

// The data section as a stream of values, ASCII tokens or binary scalars.
class PlyData {
public:
    PlyData(std::string_view bytes, const PlyHeader& h, const std::string& path)
        : bytes_(bytes), path_(path), format_(h.format), pos_(h.data_offset), scan_(bytes, path, h.data_line, h.data_offset) {}

    void at(const std::string& element, int64_t row) { element_ = &element, row_ = row; }

    [[noreturn]] void fail(const std::string& problem) const {
        if (format_ == PlyFormat::ascii) scan_.fail(problem);
        throw InputError(path_, *element_ + " " + std::to_string(row_) + ": " + problem);
    }

    double value(PlyType t) {
        if (format_ == PlyFormat::ascii) {
            const std::string_view token = scan_.next_token();
            if (token.empty()) fail("the file ends inside " + *element_ + " " + std::to_string(row_) + " (truncated?)");
            return is_integer(t) ? double(scan_.to_int(token, int_min(t), int_max(t), "value")) : scan_.to_float(token, "value");
        }
        const size_t n = type_size(t);
        if (bytes_.size() - pos_ < n) fail("the file ends inside this row (truncated?)");
        const char* p = bytes_.data() + pos_;
        pos_ += n;
        const bool be = format_ == PlyFormat::big_endian;
        switch (t) {
            case PlyType::i8: return load_scalar<int8_t>(p, be);
            case PlyType::u8: return load_scalar<uint8_t>(p, be);
            case PlyType::i16: return load_scalar<int16_t>(p, be);
            case PlyType::u16: return load_scalar<uint16_t>(p, be);
            case PlyType::i32: return load_scalar<int32_t>(p, be);
            case PlyType::u32: return load_scalar<uint32_t>(p, be);
            case PlyType::f32: return load_scalar<float>(p, be);
            case PlyType::f64: return load_scalar<double>(p, be);
            case PlyType::none: break;
        }
        return 0.0;
    }

    // A list's length, checked against what is left before any item is read.
    int64_t list_length(const PlyProperty& p) {
        const double n = value(p.count_type);
        if (n < 0) fail("list '" + p.name + "' has a negative length");
        const size_t item = format_ == PlyFormat::ascii ? 1 : type_size(p.type);
        const size_t left = format_ == PlyFormat::ascii ? scan_.remaining() : bytes_.size() - pos_;
        if (n * double(item) > double(left)) fail("list '" + p.name + "' of " + std::to_string(int64_t(n)) + " items runs past the end of the file");
        return int64_t(n);
    }

    void skip(const PlyProperty& p) {
        const int64_t n = p.is_list() ? list_length(p) : 1;
        for (int64_t i = 0; i < n; ++i) value(p.type);
    }

private:
    static int64_t int_min(PlyType t) {
        return t == PlyType::i8 ? INT8_MIN : t == PlyType::i16 ? INT16_MIN : t == PlyType::i32 ? INT32_MIN : 0;
    }
    static int64_t int_max(PlyType t) {
        switch (t) {
            case PlyType::i8: return INT8_MAX;
            case PlyType::u8: return UINT8_MAX;
            case PlyType::i16: return INT16_MAX;
            case PlyType::u16: return UINT16_MAX;
            case PlyType::i32: return INT32_MAX;
            default: return UINT32_MAX;
        }
    }

    std::string_view bytes_;
    const std::string& path_;
    PlyFormat format_;
    size_t pos_;
    TextScan scan_;
    const std::string* element_ = nullptr;
    int64_t row_ = 0;
};

// Which property of the vertex element fills which slot of the mesh (-1: absent).
struct VertexLayout {
    int position[3] = {-1, -1, -1}, normal[3] = {-1, -1, -1}, uv[2] = {-1, -1};

    explicit VertexLayout(const PlyElement& e, const std::string& path) {
        const char* xyz[3] = {"x", "y", "z"};
        const char* nxyz[3] = {"nx", "ny", "nz"};
        for (int k = 0; k < 3; ++k) position[k] = e.find(xyz[k]), normal[k] = e.find(nxyz[k]);
        for (const auto& [u, v] : {std::pair{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}})
            if (uv[0] < 0 && e.find(u) >= 0 && e.find(v) >= 0) uv[0] = e.find(u), uv[1] = e.find(v);
        for (int k = 0; k < 3; ++k)
            if (position[k] < 0 || e.props[position[k]].is_list())
                throw InputError(path, "the vertex element has no x, y and z properties");
        if (normal[0] < 0 || normal[1] < 0 || normal[2] < 0) normal[0] = -1;
    }
};

void read_vertices(PlyData& data, const PlyElement& e, Mesh& mesh, const std::string& path) {
    const VertexLayout layout(e, path);
    std::vector<double> row(e.props.size(), 0.0);
    mesh.positions.reserve(size_t(e.count));
    for (int64_t r = 0; r < e.count; ++r) {
        data.at(e.name, r);
        for (size_t k = 0; k < e.props.size(); ++k) {
            if (e.props[k].is_list()) data.skip(e.props[k]);
            else row[k] = data.value(e.props[k].type);
        }
        mesh.positions.emplace_back(row[layout.position[0]], row[layout.position[1]], row[layout.position[2]]);
        if (layout.normal[0] >= 0) mesh.normals.emplace_back(row[layout.normal[0]], row[layout.normal[1]], row[layout.normal[2]]);
        if (layout.uv[0] >= 0) mesh.uvs.emplace_back(row[layout.uv[0]], row[layout.uv[1]]);
    }
}

void read_faces(PlyData& data, const PlyElement& e, int list, int64_t vertex_count, Mesh& mesh) {
    std::vector<uint32_t> corners;
    for (int64_t r = 0; r < e.count; ++r) {
        data.at(e.name, r);
        for (size_t k = 0; k < e.props.size(); ++k) {
            if (int(k) != list) { data.skip(e.props[k]); continue; }
            const int64_t n = data.list_length(e.props[k]);
            corners.clear();
            for (int64_t i = 0; i < n; ++i) {
                const double v = data.value(e.props[k].type);
                if (!(v >= 0 && v < double(vertex_count)))
                    data.fail("vertex index " + std::to_string(int64_t(v)) + " is out of range (the file has " +
                              std::to_string(vertex_count) + " vertices)");
                corners.push_back(uint32_t(v));
            }
            for (size_t c = 1; c + 1 < corners.size(); ++c) {  // a fan; degenerate triangles are dropped
                const uint32_t a = corners[0], b = corners[c], d = corners[c + 1];
                if (a != b && b != d && a != d) mesh.indices.insert(mesh.indices.end(), {a, b, d});
            }
        }
    }
}

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& path) {
    const PlyHeader h = read_header(bytes, path);
    check_sizes(h, bytes.size() - h.data_offset, path);
    int64_t vertex_count = -1;
    for (const PlyElement& e : h.elements)
        if (e.name == "vertex") {
            if (vertex_count >= 0) throw InputError(path, "the PLY file has two vertex elements");
            VertexLayout(e, path);  // checks x, y, z before any data is read
            vertex_count = e.count;
        }
    if (vertex_count < 0) throw InputError(path, "the PLY file has no vertex element");

    Mesh mesh;
    PlyData data(bytes, h, path);
    for (const PlyElement& e : h.elements) {
        const int list = e.name == "face" ? (e.find("vertex_indices") >= 0 ? e.find("vertex_indices") : e.find("vertex_index")) : -1;
        if (e.name == "face" && (list < 0 || !e.props[list].is_list() || !is_integer(e.props[list].type)))
            throw InputError(path, "the face element has no integer vertex_indices list");
        if (e.name == "vertex") read_vertices(data, e, mesh, path);
        else if (e.name == "face") read_faces(data, e, list, vertex_count, mesh);
        else
            for (int64_t r = 0; r < e.count; ++r) {
                data.at(e.name, r);
                for (const PlyProperty& p : e.props) data.skip(p);
            }
    }
    return mesh;
}

}  // namespace rs
