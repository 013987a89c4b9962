// OBJ, PLY, OFF and STL through OpenMesh's reader. OpenMesh keeps the file's vertex order
// (vertices it must duplicate for non-manifold faces are appended) and fans polygons into
// triangles, which is what a rigger expects from a quad mesh.
#include "core/io/openmesh_load.h"
#include "core/base/input_error.h"
#include "core/io/mesh_load.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rs {

namespace {

using ReadMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh stops quietly at the first unparsable line of some formats; a file that says more
// faces than were read, or whose first bytes are not text where text is expected, is corrupt.
void check_looks_like(const std::string& path, const std::string& ext) {
    std::ifstream in(path, std::ios::binary);
    std::string head(256, '\0');
    in.read(head.data(), head.size());
    head.resize(size_t(in.gcount()));
    if (head.empty()) throw InputError(path, "the file is empty");
    if (ext == ".ply" && head.rfind("ply", 0) != 0) throw InputError(path, "not a PLY file (no 'ply' header)");
    if (ext == ".off") {
        const size_t start = head.find_first_not_of(" \t\r\n");
        if (start == std::string::npos || head.find("OFF", start) != start)
            throw InputError(path, "not an OFF file (no 'OFF' header)");
    }
}

// OpenMesh's OBJ reader silently drops a vertex whose coordinates do not parse as finite
// floats ("nan", "1e39"), which then shows up as missing triangles. Say what is wrong instead.
void check_obj_vertices(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    for (size_t number = 1; std::getline(in, line); ++number) {
        if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
        const char* p = line.c_str() + 2;
        for (int k = 0; k < 3; ++k) {
            char* end = nullptr;
            const double value = std::strtod(p, &end);
            if (end == p) throw InputError(path, "line " + std::to_string(number) + ": a vertex needs three numbers");
            if (!std::isfinite(value) || std::fabs(value) > 3.0e38)
                throw InputError(path, "line " + std::to_string(number) + ": vertex has a NaN or infinite coordinate");
            p = end;
        }
    }
}

}  // namespace

Mesh read_with_openmesh(const std::string& path) {
    std::string ext = path.substr(path.find_last_of('.'));
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    check_looks_like(path, ext);
    if (ext == ".obj") check_obj_vertices(path);

    ReadMesh om;
    om.request_vertex_normals();
    om.request_vertex_texcoords2D();
    OpenMesh::IO::Options opts = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    // OpenMesh prints its own warnings on std::cerr; we report problems ourselves.
    std::streambuf* saved = std::cerr.rdbuf();
    std::ostringstream sink;
    std::cerr.rdbuf(sink.rdbuf());
    omerr().disable();
    omlog().disable();
    const bool ok = OpenMesh::IO::read_mesh(om, path, opts);
    std::cerr.rdbuf(saved);
    if (!ok) throw InputError(path, "OpenMesh could not read the file (corrupt or truncated?)");

    Mesh mesh;
    mesh.positions.reserve(om.n_vertices());
    for (auto v : om.vertices()) {
        const auto p = om.point(v);
        mesh.positions.emplace_back(p[0], p[1], p[2]);
    }
    if (opts.vertex_has_normal()) {
        for (auto v : om.vertices()) {
            const auto n = om.normal(v);
            mesh.normals.emplace_back(n[0], n[1], n[2]);
        }
    }
    if (opts.vertex_has_texcoord()) {
        for (auto v : om.vertices()) {
            const auto t = om.texcoord2D(v);
            mesh.uvs.emplace_back(t[0], t[1]);
        }
    }
    mesh.indices.reserve(om.n_faces() * 3);
    for (auto f : om.faces())
        for (auto v : om.fv_range(f)) mesh.indices.push_back(uint32_t(v.idx()));
    return mesh;
}

}  // namespace rs
