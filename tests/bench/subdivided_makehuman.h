// The makehuman body subdivided with OpenMesh's Catmull-Clark, for benchmarks on large meshes:
// once (53,514 vertices), or twice with the quads split into triangles between the two
// (321,074 vertices), as OpenMesh writes it; returned as an OBJ file's path (written once, in
// the temp folder). `shared` is ../shared/assets.
#pragma once
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include <filesystem>
#include <string>

namespace rs::bench {

inline std::string subdivided_makehuman(const std::string& shared, int times) {
    const std::string path = (std::filesystem::temp_directory_path() / ("rigstudio_makehuman_sub" + std::to_string(times) + ".obj")).string();
    if (std::filesystem::exists(path)) return path;
    using Poly = OpenMesh::PolyMesh_ArrayKernelT<>;
    Poly poly;
    OpenMesh::IO::read_mesh(poly, shared + "/makehuman_body.obj");
    for (int k = 0; k < times; ++k) {
        if (k > 0) poly.triangulate();
        OpenMesh::Subdivider::Uniform::CatmullClarkT<Poly> subdivide;
        subdivide.attach(poly);
        subdivide(1);
        subdivide.detach();
    }
    OpenMesh::IO::write_mesh(poly, path + ".part.obj");
    std::filesystem::rename(path + ".part.obj", path);
    return path;
}

}  // namespace rs::bench
