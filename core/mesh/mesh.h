// The character mesh as loaded: original vertices (order and attributes kept for export)
// plus a welded OpenMesh topology beside it for geometry work.
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace rs {

struct Material {
    std::string name;
    glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};
    int base_color_texture = -1;  // index into Mesh::textures, -1 if none
};

struct Texture {
    std::string name;
    std::string mime_type;        // "image/png", "image/jpeg"
    std::vector<uint8_t> encoded; // the image file's bytes, carried to export as they were
};

// A run of triangles sharing one material (a glTF primitive, an OBJ group).
struct Primitive {
    uint32_t first_index = 0;  // into Mesh::indices
    uint32_t index_count = 0;
    int material = -1;         // into Mesh::materials, -1 for the default material
};

struct Bounds {
    glm::vec3 min{0.0f}, max{0.0f};
    glm::vec3 size() const { return max - min; }
    glm::vec3 center() const { return 0.5f * (min + max); }
};

struct Mesh {
    std::string source;                 // file it came from (for messages)
    std::vector<glm::vec3> positions;   // original vertex order
    std::vector<glm::vec3> normals;     // empty or one per vertex
    std::vector<glm::vec2> uvs;         // empty or one per vertex
    std::vector<uint32_t> indices;      // triangle list into positions
    std::vector<Primitive> primitives;
    std::vector<Material> materials;
    std::vector<Texture> textures;

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
};

Bounds compute_bounds(const Mesh& mesh);

// Area-weighted vertex normals, used when a file has none.
void compute_normals(Mesh& mesh);

}  // namespace rs
