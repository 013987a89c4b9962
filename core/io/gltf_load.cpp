// glTF 2.0 reader: every triangle primitive of every mesh node in the default scene, with the
// node world transforms applied. A skinned file comes in its bind pose (its mesh node's world
// transform applied, as the files in shared/assets are authored); its skin is set aside, and
// read_gltf_skin reads it back (joints, inverse binds, weights in the same vertex order).
// read_gltf_project_extras reads a RigStudio export's project from asset.extras.rigstudio.
#include "core/io/gltf_load.h"
#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/io/mesh_load.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <functional>

namespace rs {

namespace {

// Keeps images encoded (as in the file) instead of decoding them: an export carries the
// original bytes, and loading stays fast.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

// tinygltf's words for a refusal, made one short line: nlohmann's "[json.exception...] " tag
// dropped, and cut (its messages can quote a whole base64 buffer).
std::string library_reason(const std::string& err) {
    std::string text = one_line(err);
    for (size_t tag = text.find("[json.exception."); tag != std::string::npos; tag = text.find("[json.exception."))
        text.erase(tag, text.find("] ", tag) == std::string::npos ? text.size() : text.find("] ", tag) + 2 - tag);
    return text.size() > 160 ? text.substr(0, 160) + "..." : text;
}

glm::mat4 local_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::dmat4 m = glm::make_mat4(node.matrix.data());
        return glm::mat4(m);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3)
        t = glm::translate(glm::mat4(1.0f), glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        r = glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3)
        s = glm::scale(glm::mat4(1.0f), glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return t * r * s;
}

// Reads accessor element `i` component-wise as floats (handles normalized integer types).
class AccessorReader {
public:
    // `min_components`: what the caller reads of each element (3 for a POSITION), checked here.
    AccessorReader(const tinygltf::Model& model, int accessor_index, const std::string& path, int min_components = 1)
        : accessor_(checked_accessor(model, accessor_index, path)) {
        const std::string name = "accessor " + std::to_string(accessor_index);
        if (accessor_.bufferView < 0 || accessor_.bufferView >= int(model.bufferViews.size()))
            throw InputError(path, name + " has no buffer view");
        const tinygltf::BufferView& view = model.bufferViews[accessor_.bufferView];
        if (view.buffer < 0 || view.buffer >= int(model.buffers.size()))
            throw InputError(path, "buffer view " + std::to_string(accessor_.bufferView) + " has no buffer");
        const tinygltf::Buffer& buffer = model.buffers[view.buffer];
        components_ = tinygltf::GetNumComponentsInType(accessor_.type);
        component_size_ = tinygltf::GetComponentSizeInBytes(accessor_.componentType);
        if (components_ <= 0 || component_size_ <= 0) throw InputError(path, name + " has an unknown type");
        if (components_ < min_components)
            throw InputError(path, name + " has " + std::to_string(components_) + " components per element, " +
                                       std::to_string(min_components) + " are needed here");
        stride_ = view.byteStride ? view.byteStride : size_t(components_ * component_size_);
        // Every offset and length is the file's word: sum them in 128 bits, so none can wrap.
        using u128 = unsigned __int128;
        const u128 start = u128(view.byteOffset) + accessor_.byteOffset;
        const u128 element = u128(components_) * u128(component_size_);
        const u128 end = accessor_.count ? start + u128(stride_) * (accessor_.count - 1) + element : start;
        if (end > u128(view.byteOffset) + view.byteLength || u128(view.byteOffset) + view.byteLength > buffer.data.size())
            throw InputError(path, name + " reads past the end of its buffer view or buffer (truncated file?)");
        data_ = buffer.data.data() + size_t(start);
    }
    size_t count() const { return accessor_.count; }
    int components() const { return components_; }

    float get(size_t i, int c) const {
        const unsigned char* p = data_ + i * stride_ + c * component_size_;
        switch (accessor_.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return accessor_.normalized ? *p / 255.0f : *p;
            case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return accessor_.normalized ? std::max(v / 127.0f, -1.0f) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return accessor_.normalized ? v / 65535.0f : v; }
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return accessor_.normalized ? std::max(v / 32767.0f, -1.0f) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return float(v); }
        }
        return 0.0f;
    }
    uint32_t get_index(size_t i) const {
        const unsigned char* p = data_ + i * stride_;
        switch (accessor_.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
            default: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        }
    }

    // Indices are unsigned bytes, shorts or ints (glTF 2.0, 3.7.2.1); anything else would be
    // read with the wrong size.
    void require_index_type(const std::string& path) const {
        const int t = accessor_.componentType;
        if (components_ != 1 || (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                 t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            throw InputError(path, "the indices are not unsigned byte, short or int scalars");
    }

private:
    static const tinygltf::Accessor& checked_accessor(const tinygltf::Model& model, int index, const std::string& path) {
        if (index < 0 || index >= int(model.accessors.size())) throw InputError(path, "accessor " + std::to_string(index) + " does not exist");
        return model.accessors[index];
    }
    const tinygltf::Accessor& accessor_;
    const unsigned char* data_ = nullptr;
    size_t stride_ = 0;
    int components_ = 0, component_size_ = 0;
};

constexpr int kMaxNodeDepth = 1000;  // far past any character's hierarchy; bounds the recursion
constexpr size_t kMaxElements = size_t(1) << 25;

struct GltfReader {
    const tinygltf::Model& model;
    const std::string& path;
    Mesh mesh;
    SkinWeights* weights = nullptr;  // read_gltf_skin's output, one entry per vertex read
    std::vector<char> reads_skin{};   // with `weights`: per skin, whether its weights are read
    std::vector<int> rigid_joint{};   // with `weights`: per node, the joint an unskinned mesh there follows, or -1

    // Primitives of one node that share their vertex accessors (as RigStudio's exports and many
    // tools write them) share their vertices: (node, POSITION, NORMAL, TEXCOORD_0, JOINTS_0) -> base.
    std::map<std::array<int, 5>, uint32_t> shared_vertices{};

    int attribute(const tinygltf::Primitive& prim, const char* name) const {
        const auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    }

    void read_primitive(const tinygltf::Primitive& prim, const glm::mat4& world, int node_skin, int node_index) {
        if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) return;  // points/lines/strips: not a surface we rig
        const auto pos_it = prim.attributes.find("POSITION");
        if (pos_it == prim.attributes.end()) return;
        AccessorReader pos(model, pos_it->second, path, 3);
        const std::array<int, 5> key{node_index, pos_it->second, attribute(prim, "NORMAL"), attribute(prim, "TEXCOORD_0"),
                                     attribute(prim, "JOINTS_0")};
        const auto known = shared_vertices.find(key);
        const uint32_t base = known != shared_vertices.end() ? known->second : uint32_t(mesh.positions.size());
        if (known == shared_vertices.end()) {
            // Nodes may share one large accessor: a cap on what is read keeps the time and the
            // memory bounded whatever the file repeats.
            if (mesh.positions.size() + pos.count() > kMaxElements) throw InputError(path, "the scene has more than 32M vertices");
            shared_vertices.emplace(key, base);
            const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(world));
            for (size_t i = 0; i < pos.count(); ++i)
                mesh.positions.push_back(glm::vec3(world * glm::vec4(pos.get(i, 0), pos.get(i, 1), pos.get(i, 2), 1.0f)));
            read_normals(prim, normal_matrix, base, pos.count());
            read_uvs(prim, base, pos.count());
            if (weights) read_weights(prim, node_skin, node_index, pos.count());
        }
        Primitive out{uint32_t(mesh.indices.size()), 0, prim.material};
        const bool flip = glm::determinant(glm::mat3(world)) < 0.0f;  // mirrored node: keep CCW outward
        if (prim.indices >= 0) {
            AccessorReader idx(model, prim.indices, path);
            idx.require_index_type(path);
            if (mesh.indices.size() + idx.count() > kMaxElements) throw InputError(path, "the scene has more than 32M triangle corners");
            for (size_t i = 0; i + 2 < idx.count(); i += 3) push_triangle(base, idx.get_index(i), idx.get_index(i + 1), idx.get_index(i + 2), flip);
        } else {
            for (uint32_t i = 0; i + 2 < pos.count(); i += 3) push_triangle(base, i, i + 1, i + 2, flip);
        }
        out.index_count = uint32_t(mesh.indices.size()) - out.first_index;
        mesh.primitives.push_back(out);
    }

    void push_triangle(uint32_t base, uint32_t a, uint32_t b, uint32_t c, bool flip) {
        mesh.indices.push_back(base + a);
        mesh.indices.push_back(base + (flip ? c : b));
        mesh.indices.push_back(base + (flip ? b : c));
    }

    void read_normals(const tinygltf::Primitive& prim, const glm::mat3& m, uint32_t base, size_t count) {
        const auto it = prim.attributes.find("NORMAL");
        // Normals are all-or-nothing across primitives; a gap is filled by compute_normals later.
        if (it == prim.attributes.end()) { mesh.normals.clear(); missing_normals = true; return; }
        if (missing_normals) return;
        AccessorReader n(model, it->second, path, 3);
        if (n.count() != count) throw InputError(path, "NORMAL count differs from POSITION count");
        mesh.normals.resize(base);
        for (size_t i = 0; i < count; ++i) {
            const glm::vec3 v = m * glm::vec3(n.get(i, 0), n.get(i, 1), n.get(i, 2));
            const float len = glm::length(v);
            mesh.normals.push_back(len > 0.0f ? v / len : glm::vec3(0, 1, 0));
        }
    }

    // JOINTS_n/WEIGHTS_n into the weights' slots 4n..4n+3 when the node's skin is read; an
    // unskinned mesh under a joint weighted 1 to it; any other vertex zero weights.
    void read_weights(const tinygltf::Primitive& prim, int node_skin, int node_index, size_t count) {
        const size_t base = weights->bones.size() / size_t(weights->slots);
        weights->bones.resize((base + count) * weights->slots, 0);
        weights->weights.resize((base + count) * weights->slots, 0.0f);
        const bool skinned = node_skin >= 0 && size_t(node_skin) < reads_skin.size() && reads_skin[size_t(node_skin)];
        if (node_skin < 0 && rigid_joint[size_t(node_index)] >= 0)
            for (size_t i = 0; i < count; ++i) {
                weights->bones[(base + i) * weights->slots] = uint16_t(rigid_joint[size_t(node_index)]);
                weights->weights[(base + i) * weights->slots] = 1.0f;
            }
        for (int set = 0; skinned && set * 4 < weights->slots; ++set) {
            const auto j = prim.attributes.find("JOINTS_" + std::to_string(set));
            const auto w = prim.attributes.find("WEIGHTS_" + std::to_string(set));
            if (j == prim.attributes.end() || w == prim.attributes.end()) continue;
            AccessorReader joints(model, j->second, path, 4), values(model, w->second, path, 4);
            if (joints.count() != count || values.count() != count) throw InputError(path, "JOINTS or WEIGHTS count differs from POSITION count");
            for (size_t i = 0; i < count; ++i)
                for (int k = 0; k < 4; ++k) {
                    const size_t slot = (base + i) * weights->slots + set * 4 + k;
                    const float joint = joints.get(i, k);  // read_gltf_skin checks it against the joints
                    weights->bones[slot] = joint >= 0.0f && joint <= 65535.0f ? uint16_t(joint) : uint16_t(65535);
                    weights->weights[slot] = values.get(i, k);
                }
        }
    }

    void read_uvs(const tinygltf::Primitive& prim, uint32_t base, size_t count) {
        const auto it = prim.attributes.find("TEXCOORD_0");
        mesh.uvs.resize(base, glm::vec2(0.0f));
        if (it == prim.attributes.end()) { mesh.uvs.resize(base + count, glm::vec2(0.0f)); return; }
        AccessorReader uv(model, it->second, path, 2);
        for (size_t i = 0; i < count; ++i) mesh.uvs.push_back(glm::vec2(uv.get(i, 0), uv.get(i, 1)));
    }

    // The nodes form trees (glTF 2.0, 3.5.3): a node reached twice is a cycle or a shared child,
    // which could otherwise make the walk exponential in the number of nodes.
    void visit(int node_index, const glm::mat4& parent, int depth) {
        if (node_index < 0 || node_index >= int(model.nodes.size()))
            throw InputError(path, "node " + std::to_string(node_index) + " does not exist");
        visited.resize(model.nodes.size(), false);
        if (visited[node_index])
            throw InputError(path, "node " + std::to_string(node_index) + " is reached twice (the node tree has a cycle or a shared child)");
        visited[node_index] = true;
        if (depth > kMaxNodeDepth) throw InputError(path, "the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
        const tinygltf::Node& node = model.nodes[node_index];
        const glm::mat4 world = parent * local_matrix(node);
        if (node.mesh >= 0) {
            if (node.mesh >= int(model.meshes.size())) throw InputError(path, "node " + std::to_string(node_index) + " uses a mesh that does not exist");
            for (const tinygltf::Primitive& prim : model.meshes[node.mesh].primitives) read_primitive(prim, world, node.skin, node_index);
        }
        for (int child : node.children) visit(child, world, depth + 1);
    }

    void read_materials() {
        for (const tinygltf::Material& m : model.materials) {
            Material out;
            out.name = m.name;
            const auto& f = m.pbrMetallicRoughness.baseColorFactor;
            if (f.size() == 4) out.base_color = glm::vec4(f[0], f[1], f[2], f[3]);
            const int tex = m.pbrMetallicRoughness.baseColorTexture.index;
            if (tex >= 0 && tex < int(model.textures.size()) && model.textures[tex].source < int(model.images.size()))
                out.base_color_texture = std::max(model.textures[tex].source, -1);
            mesh.materials.push_back(out);
        }
        for (const tinygltf::Image& img : model.images)
            mesh.textures.push_back({img.name, img.mimeType, img.image});
    }

    bool missing_normals = false;
    std::vector<bool> visited = {};
};

// External buffers and images (a .gltf's "uri"): only regular files of a sane size are read, so a
// uri naming a device or a huge file cannot hang or exhaust memory.
bool read_external_file(std::vector<unsigned char>* out, std::string* err, const std::string& file, void*) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec) || std::filesystem::file_size(file, ec) > (uintmax_t(1) << 30) || ec) {
        if (err) *err += "external file '" + file + "' is not a regular file under 1 GiB. ";
        return false;
    }
    return tinygltf::ReadWholeFile(out, err, file, nullptr);
}

// The GLB container (glTF 2.0, 4.4): magic, version 2, a length within the file, a JSON chunk
// within that length. tinygltf checks most of this too; here every refusal names the field.
std::string_view glb_json_chunk(const std::string& bytes, const std::string& path) {
    if (bytes.size() < 20) throw InputError(path, "not a readable glTF file (shorter than a GLB header)");
    uint32_t magic, version, length, chunk_length, chunk_type;
    std::memcpy(&magic, bytes.data(), 4);
    std::memcpy(&version, bytes.data() + 4, 4);
    std::memcpy(&length, bytes.data() + 8, 4);
    std::memcpy(&chunk_length, bytes.data() + 12, 4);
    std::memcpy(&chunk_type, bytes.data() + 16, 4);
    if (magic != 0x46546C67u) throw InputError(path, "not a readable glTF file (no 'glTF' magic)");
    if (version != 2) throw InputError(path, "not a readable glTF file (GLB version " + std::to_string(version) + ", only 2 is read)");
    if (length > bytes.size()) throw InputError(path, "not a readable glTF file (the header says " + std::to_string(length) +
                                                          " bytes, the file has " + std::to_string(bytes.size()) + ": truncated?)");
    if (chunk_type != 0x4E4F534Au || uint64_t(chunk_length) + 20 > length)
        throw InputError(path, "not a readable glTF file (the first chunk is not JSON within the file's length)");
    return std::string_view(bytes).substr(20, chunk_length);
}

tinygltf::Model load_model(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) > (uintmax_t(1) << 30) && !ec) throw InputError(path, "the file is larger than 1 GiB");
    const std::string bytes = read_text_file(path);
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    const std::string_view json_text = binary ? glb_json_chunk(bytes, path) : std::string_view(bytes);
    if (json_nesting_depth(json_text) > kMaxJsonDepth)
        throw InputError(path, "not a readable glTF file (JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels)");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_encoded_image, nullptr);
    loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_external_file, &tinygltf::WriteWholeFile, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         unsigned(bytes.size()), base_dir)
                           : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base_dir);
    if (!ok) throw InputError(path, "not a readable glTF file (" + library_reason(err.empty() ? "unknown error" : err) + ")");
    return model;
}

// Visits the default scene (or every root node) in order, as read_gltf and read_gltf_skin do.
void read_scene(GltfReader& reader) {
    const tinygltf::Model& model = reader.model;
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 && model.defaultScene < int(model.scenes.size()) ? model.defaultScene : 0;
        roots = model.scenes[scene].nodes;
    } else {
        // No scene: every node that is no one's child is a root.
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const auto& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && c < int(is_child.size())) is_child[c] = true;
        for (int i = 0; i < int(model.nodes.size()); ++i)
            if (!is_child[i]) roots.push_back(i);
    }
    for (int root : roots) reader.visit(root, glm::mat4(1.0f), 0);
}

}  // namespace

Mesh read_gltf(const std::string& path) {
    const tinygltf::Model model = load_model(path);
    GltfReader reader{model, path, {}};
    reader.read_materials();
    read_scene(reader);
    if (reader.missing_normals) reader.mesh.normals.clear();
    for (Primitive& p : reader.mesh.primitives)
        if (p.material >= int(reader.mesh.materials.size())) p.material = -1;
    return std::move(reader.mesh);
}

// ---- reading a skin back ----------------------------------------------------------------------

glm::mat4 GltfJointPose::matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

namespace {

GltfJointPose node_pose(const tinygltf::Node& node) {
    GltfJointPose p;
    if (node.matrix.size() == 16) {  // T * R * S from the matrix's columns
        const glm::mat4 m = local_matrix(node);
        p.translation = glm::vec3(m[3]);
        for (int c = 0; c < 3; ++c) p.scale[c] = glm::length(glm::vec3(m[c]));
        const glm::mat3 r(glm::vec3(m[0]) / p.scale[0], glm::vec3(m[1]) / p.scale[1], glm::vec3(m[2]) / p.scale[2]);
        p.rotation = glm::normalize(glm::quat_cast(r));
        return p;
    }
    if (node.translation.size() == 3) p.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
    if (node.rotation.size() == 4)
        p.rotation = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
    if (node.scale.size() == 3) p.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
    return p;
}

// Every animation's first key per animated joint; other joints keep their node's transform.
std::vector<GltfClip> read_clips(const tinygltf::Model& model, const std::vector<int>& joint_of_node, const GltfSkin& skin,
                                 const std::string& path) {
    std::vector<GltfClip> clips;
    for (const tinygltf::Animation& anim : model.animations) {
        GltfClip clip{anim.name, skin.nodes};
        for (const tinygltf::AnimationChannel& ch : anim.channels) {
            if (ch.target_node < 0 || ch.target_node >= int(joint_of_node.size()) || joint_of_node[ch.target_node] < 0) continue;
            if (ch.sampler < 0 || ch.sampler >= int(anim.samplers.size())) throw InputError(path, "animation '" + anim.name + "' has a channel without a sampler");
            AccessorReader out(model, anim.samplers[ch.sampler].output, path, ch.target_path == "rotation" ? 4 : 3);
            if (out.count() == 0) continue;
            GltfJointPose& p = clip.joints[joint_of_node[ch.target_node]];
            if (ch.target_path == "translation") p.translation = glm::vec3(out.get(0, 0), out.get(0, 1), out.get(0, 2));
            else if (ch.target_path == "rotation") p.rotation = glm::quat(out.get(0, 3), out.get(0, 0), out.get(0, 1), out.get(0, 2));
            else if (ch.target_path == "scale") p.scale = glm::vec3(out.get(0, 0), out.get(0, 1), out.get(0, 2));
        }
        clips.push_back(std::move(clip));
    }
    return clips;
}

}  // namespace

GltfSkin read_gltf_skin(const std::string& path) {
    const tinygltf::Model model = load_model(path);
    if (model.skins.empty()) throw InputError(path, "the file has no skin");
    const tinygltf::Skin& skin = model.skins[0];
    const int node_count = int(model.nodes.size());
    std::vector<int> joint_of_node(node_count, -1), parent_of_node(node_count, -1);
    for (int n = 0; n < node_count; ++n)
        for (int c : model.nodes[n].children)
            if (c >= 0 && c < node_count) parent_of_node[c] = n;
    GltfSkin out;
    for (size_t j = 0; j < skin.joints.size(); ++j) {
        const int node = skin.joints[j];
        if (node < 0 || node >= node_count) throw InputError(path, "skin joint " + std::to_string(j) + " is not a node");
        joint_of_node[node] = int(j);
    }
    for (int node : skin.joints) {
        out.names.push_back(model.nodes[node].name);
        out.parents.push_back(parent_of_node[node] >= 0 ? joint_of_node[parent_of_node[node]] : -1);
        out.nodes.push_back(node_pose(model.nodes[node]));
    }
    out.inverse_bind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (skin.inverseBindMatrices >= 0) {
        AccessorReader ibm(model, skin.inverseBindMatrices, path, 16);
        if (ibm.count() < skin.joints.size() || ibm.components() != 16) throw InputError(path, "the skin's inverse bind matrices do not match its joints");
        for (size_t j = 0; j < skin.joints.size(); ++j)
            for (int c = 0; c < 16; ++c) out.inverse_bind[j][c / 4][c % 4] = ibm.get(j, c);
    }
    // gltf_joint_world follows parents recursively: a cycle among the joints is refused here, in
    // one pass (each joint is walked once: 1 on the current chain, 2 known to reach a root).
    std::vector<char> state(out.parents.size(), 0);
    std::vector<int> chain;
    for (size_t j = 0; j < out.parents.size(); ++j) {
        chain.clear();
        for (int k = int(j); k >= 0 && state[k] != 2; k = out.parents[k]) {
            if (state[k] == 1) throw InputError(path, "the skin's joints have a cycle of parents");
            state[k] = 1;
            chain.push_back(k);
        }
        for (int k : chain) state[k] = 2;
    }
    out.skeleton = skin.skeleton >= 0 && skin.skeleton < node_count ? joint_of_node[skin.skeleton] : -1;
    // The skins over the same joints (one character cut into pieces, each with its own skin)
    // are read as one; a mesh hung unskinned under a joint (a robot's rigid parts) follows it.
    std::vector<char> reads_skin(model.skins.size(), 0);
    for (size_t s = 0; s < model.skins.size(); ++s) reads_skin[s] = model.skins[s].joints == skin.joints;
    std::vector<int> rigid_joint(node_count, -1);
    for (int n = 0; n < node_count; ++n) {
        if (model.nodes[n].mesh < 0 || model.nodes[n].skin >= 0) continue;
        int depth = 0;  // bounded: deeper trees and cycles of parents are refused by read_scene below
        for (int k = n; k >= 0 && depth++ <= kMaxNodeDepth && rigid_joint[n] < 0; k = parent_of_node[k]) rigid_joint[n] = joint_of_node[k];
    }
    for (int n = 0; n < node_count; ++n) {
        if (model.nodes[n].skin != 0 || model.nodes[n].mesh < 0) continue;
        // Bounded by node_count: a cycle of parents is refused by read_scene below.
        int depth = 0;
        for (int k = n; k >= 0 && depth++ <= node_count; k = parent_of_node[k]) out.mesh_world = local_matrix(model.nodes[k]) * out.mesh_world;
        break;
    }

    out.weights.slots = 4;  // 8 when the skin's meshes carry a second set
    for (const tinygltf::Node& n : model.nodes)
        if (n.skin >= 0 && size_t(n.skin) < reads_skin.size() && reads_skin[size_t(n.skin)] && n.mesh >= 0 &&
            n.mesh < int(model.meshes.size()))
            for (const tinygltf::Primitive& prim : model.meshes[n.mesh].primitives)
                if (prim.attributes.count("JOINTS_1")) out.weights.slots = 8;
    GltfReader reader{model, path, {}};
    reader.weights = &out.weights;
    reader.reads_skin = std::move(reads_skin);
    reader.rigid_joint = std::move(rigid_joint);
    read_scene(reader);
    for (size_t slot = 0; slot < out.weights.bones.size(); ++slot)
        if (out.weights.weights[slot] != 0.0f && out.weights.bones[slot] >= out.names.size())
            throw InputError(path, "vertex " + std::to_string(slot / out.weights.slots) + " uses joint " +
                                       std::to_string(out.weights.bones[slot]) + " but the skin has " + std::to_string(out.names.size()));
    out.clips = read_clips(model, joint_of_node, out, path);
    return out;
}

std::vector<glm::mat4> gltf_joint_world(const GltfSkin& skin, const std::vector<GltfJointPose>& pose) {
    std::vector<glm::mat4> world(skin.names.size());
    std::vector<bool> done(world.size(), false);
    // Parents may come after their children in a skin's list: resolve each chain on demand.
    std::function<const glm::mat4&(int)> at = [&](int j) -> const glm::mat4& {
        if (!done[j]) {
            world[j] = skin.parents[j] >= 0 ? at(skin.parents[j]) * pose[j].matrix() : pose[j].matrix();
            done[j] = true;
        }
        return world[j];
    };
    for (size_t j = 0; j < world.size(); ++j) at(int(j));
    return world;
}

// ---- a RigStudio export's project ------------------------------------------------------------

std::string read_gltf_project_extras(const std::string& path) {
    const auto ends_with = [&](const char* e) { return path.size() >= std::strlen(e) && path.compare(path.size() - std::strlen(e), std::strlen(e), e) == 0; };
    if (!ends_with(".glb") && !ends_with(".gltf") && !ends_with(".GLB") && !ends_with(".GLTF")) return "";
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::string text;
    char header[20];
    if (in.read(header, 20) && std::memcmp(header, "glTF", 4) == 0) {  // GLB: only the JSON chunk
        uint32_t length = 0, type = 0;
        std::memcpy(&length, header + 12, 4);
        std::memcpy(&type, header + 16, 4);
        if (type != 0x4E4F534Au || length > (1u << 30)) return "";
        text.resize(length);
        if (!in.read(text.data(), std::streamsize(length))) return "";
    } else {
        in.clear();
        in.seekg(0);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (json_nesting_depth(text) > kMaxJsonDepth) return "";  // load_mesh names the problem
    const json j = json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("asset") || !j["asset"].is_object()) return "";
    const json& asset = j["asset"];
    if (!asset.contains("extras") || !asset["extras"].is_object() || !asset["extras"].contains("rigstudio")) return "";
    return asset["extras"]["rigstudio"].dump();
}

}  // namespace rs
