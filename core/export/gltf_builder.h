// Filling a tinygltf::Model with binary data: one buffer (a GLB's BIN chunk, or a .gltf's data
// URI) holding every array in its own 4-byte aligned buffer view, and accessors into them.
#pragma once
#include "core/base/json_util.h"

#include <tiny_gltf.h>

#include <vector>

namespace rs {

class GltfBuilder {
public:
    explicit GltfBuilder(tinygltf::Model& model);

    // Appends raw bytes as a buffer view; target is TINYGLTF_TARGET_ARRAY_BUFFER,
    // TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER or 0 (animation, inverse bind and image data).
    int add_view(const void* data, size_t bytes, int target);
    int add_accessor(int view, size_t byte_offset, int component, int type, size_t count, bool normalized = false);

    // A whole array as one view and one accessor.
    template <class T>
    int add_array(const std::vector<T>& values, int component, int type, int target, bool normalized = false) {
        const int view = add_view(values.data(), values.size() * sizeof(T), target);
        const size_t per_element = size_t(tinygltf::GetNumComponentsInType(type) * tinygltf::GetComponentSizeInBytes(component));
        return add_accessor(view, 0, component, type, values.size() * sizeof(T) / per_element, normalized);
    }

    tinygltf::Model& model() { return model_; }

private:
    tinygltf::Model& model_;
};

// JSON (the project) as a tinygltf extras value: objects, arrays, strings, numbers, booleans.
tinygltf::Value gltf_value(const json& j);

}  // namespace rs
