#include "core/export/gltf_builder.h"

namespace rs {

GltfBuilder::GltfBuilder(tinygltf::Model& model) : model_(model) {
    if (model_.buffers.empty()) model_.buffers.emplace_back();
}

int GltfBuilder::add_view(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buf = model_.buffers[0].data;
    buf.resize((buf.size() + 3) / 4 * 4, 0);  // every view starts 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size()) - 1;
}

int GltfBuilder::add_accessor(int view, size_t byte_offset, int component, int type, size_t count, bool normalized) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = byte_offset;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    model_.accessors.push_back(a);
    return int(model_.accessors.size()) - 1;
}

tinygltf::Value gltf_value(const json& j) {
    switch (j.type()) {
        case json::value_t::object: {
            tinygltf::Value::Object o;
            for (auto it = j.begin(); it != j.end(); ++it) o.emplace(it.key(), gltf_value(it.value()));
            return tinygltf::Value(std::move(o));
        }
        case json::value_t::array: {
            tinygltf::Value::Array a;
            for (const json& v : j) a.push_back(gltf_value(v));
            return tinygltf::Value(std::move(a));
        }
        case json::value_t::string: return tinygltf::Value(j.get<std::string>());
        case json::value_t::boolean: return tinygltf::Value(j.get<bool>());
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return tinygltf::Value(j.get<int>());
        case json::value_t::number_float: return tinygltf::Value(j.get<double>());
        default: return tinygltf::Value();
    }
}

}  // namespace rs
