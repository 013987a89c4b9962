// A mesh's materials on the GPU: each material's base colour factor and, when it has one that
// decodes, its base-colour texture as an sRGB texture (so sampling returns linear values, as
// the glTF specification defines the factor). A texture that cannot be used leaves its
// materials with their factor alone, and is reported once, when the mesh is uploaded.
#pragma once
#include "core/mesh/mesh.h"
#include "render/gl.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rs {

struct GpuMaterial {
    glm::vec4 factor{1.0f};  // linear RGBA
    GLuint texture = 0;      // 0: the factor alone
};

class GpuMaterials {
public:
    GpuMaterials() = default;
    ~GpuMaterials() { clear(); }
    GpuMaterials(const GpuMaterials&) = delete;
    GpuMaterials& operator=(const GpuMaterials&) = delete;

    // Replaces what was uploaded by the mesh's materials and textures. Returns one line per
    // texture that could not be used, naming the mesh's file, the texture and the problem.
    std::vector<std::string> upload(const Mesh& mesh);
    void clear();
    // The material of a primitive (Primitive::material), or nullptr for -1 or out of range.
    const GpuMaterial* find(int material) const;

private:
    std::vector<GpuMaterial> materials_;
    std::vector<GLuint> textures_;  // per Mesh::textures, 0 where one failed
};

}  // namespace rs
