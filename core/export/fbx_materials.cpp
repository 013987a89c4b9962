#include "core/export/fbx_materials.h"

#include <algorithm>

namespace rs {

std::vector<int32_t> fbx_triangle_materials(const Mesh& mesh, size_t* count) {
    const int32_t fallback = int32_t(mesh.materials.size());
    std::vector<int32_t> out(mesh.triangle_count(), fallback);
    for (const Primitive& p : mesh.primitives)
        for (uint32_t t = p.first_index / 3; t < (p.first_index + p.index_count) / 3 && t < out.size(); ++t)
            out[t] = p.material >= 0 && p.material < fallback ? p.material : fallback;
    *count = mesh.materials.size() + (std::find(out.begin(), out.end(), fallback) != out.end() ? 1 : 0);
    return out;
}

namespace {

std::string image_extension(const Texture& t) {
    const auto& b = t.encoded;
    if (t.mime_type == "image/jpeg" || (b.size() > 3 && b[0] == 0xFF && b[1] == 0xD8)) return ".jpg";
    return ".png";
}

// The texture embedded once (a Video with the image's bytes as Content, and its Texture),
// returning the Texture's id.
int64_t add_texture(FbxObjects& objects, const Texture& t, size_t index) {
    const std::string name = t.name.empty() ? "texture" + std::to_string(index) : t.name;
    const std::string file = name + image_extension(t);
    int64_t video = 0, texture = 0;
    FbxRecord& v = objects.add("Video", name, "Video", "Clip", &video);
    v.add(FbxRecord("Type")).str("Clip");
    fbx_p_string(v.add(FbxRecord("Properties70")), "Path", file);
    v.add(FbxRecord("UseMipMap")).i32(0);
    v.add(FbxRecord("Filename")).str(file);
    v.add(FbxRecord("RelativeFilename")).str(file);
    v.add(FbxRecord("Content")).raw(t.encoded);
    FbxRecord& x = objects.add("Texture", name, "Texture", "", &texture);
    x.add(FbxRecord("Type")).str("TextureVideoClip");
    x.add(FbxRecord("Version")).i32(202);
    x.add(FbxRecord("TextureName")).str(fbx_object_name(name, "Texture"));
    x.add(FbxRecord("Media")).str(fbx_object_name(name, "Video"));
    x.add(FbxRecord("FileName")).str(file);
    x.add(FbxRecord("RelativeFilename")).str(file);
    x.add(FbxRecord("ModelUVTranslation")).f64(0.0).f64(0.0);
    x.add(FbxRecord("ModelUVScaling")).f64(1.0).f64(1.0);
    x.add(FbxRecord("Texture_Alpha_Source")).str("None");
    x.add(FbxRecord("Cropping")).i32(0).i32(0).i32(0).i32(0);
    objects.connect(video, texture);
    return texture;
}

int64_t add_material(FbxObjects& objects, const Material& m) {
    int64_t id = 0;
    FbxRecord& r = objects.add("Material", m.name.empty() ? "material" : m.name, "Material", "", &id);
    r.add(FbxRecord("Version")).i32(102);
    r.add(FbxRecord("ShadingModel")).str("phong");
    r.add(FbxRecord("MultiLayer")).i32(0);
    FbxRecord& p = r.add(FbxRecord("Properties70"));
    fbx_p_color(p, "DiffuseColor", glm::dvec3(m.base_color));
    fbx_p_number(p, "DiffuseFactor", 1.0);
    fbx_p_number(p, "TransparencyFactor", 1.0 - double(m.base_color.a));
    fbx_p_number(p, "Opacity", double(m.base_color.a));
    return id;
}

}  // namespace

void add_fbx_materials(FbxObjects& objects, const Mesh& mesh, size_t count, int64_t model) {
    std::vector<int64_t> textures(mesh.textures.size(), 0);
    for (size_t i = 0; i < count; ++i) {
        const Material m = i < mesh.materials.size() ? mesh.materials[i] : Material{"default"};
        const int64_t id = add_material(objects, m);
        objects.connect(id, model);  // in order: the geometry's material indices count these
        const int t = m.base_color_texture;
        if (t < 0 || size_t(t) >= mesh.textures.size() || mesh.textures[t].encoded.empty()) continue;
        if (!textures[t]) textures[t] = add_texture(objects, mesh.textures[t], size_t(t));
        objects.connect(textures[t], id, "DiffuseColor");
    }
}

}  // namespace rs
