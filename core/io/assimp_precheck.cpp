#include "core/io/assimp_precheck.h"
#include "core/io/collada_precheck.h"

#include "core/base/input_error.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace rs {

namespace {

void too_deep(const std::string& path, const char* what) {
    throw InputError(path, std::string(what) + " nested deeper than " + std::to_string(kMaxAssimpNesting) + " levels");
}

void too_many_models(const std::string& path) {
    throw InputError(path, "more than " + std::to_string(kMaxAssimpModels) + " Model objects");
}

// Assimp reads a geometry's "Layer" index without checking it is there (found by the fuzzer).
void layer_without_index(const std::string& path) {
    throw InputError(path, "not a readable FBX file (a Layer has no index)");
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// ASCII FBX and text .x: braces outside quoted strings and comments (`comment` to the line's
// end). For FBX (`models`), the "Model:" objects, which sit one level in (under "Objects:").
void check_braces(std::string_view s, const char* comment, const std::string& path, bool models) {
    int depth = 0, model_count = 0;
    bool line_start = true;
    for (size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (line_start && models && depth == 1 && s.compare(i, 6, "Model:") == 0 && ++model_count > kMaxAssimpModels)
            too_many_models(path);
        if (line_start && models && s.compare(i, 6, "Layer:") == 0) {
            const size_t value = s.find_first_not_of(" \t", i + 6);
            if (value == std::string_view::npos || s[value] == '{' || s[value] == '\n' || s[value] == '\r') layer_without_index(path);
        }
        line_start = c == '\n' || (line_start && is_space(c));
        if (c == '"') {
            const size_t close = s.find('"', i + 1);
            if (close == std::string_view::npos) return;  // Assimp refuses the open string
            i = close;
        } else if (s.compare(i, std::strlen(comment), comment) == 0) {
            const size_t eol = s.find('\n', i);
            if (eol == std::string_view::npos) return;
            i = eol - 1;
        } else if (c == '*' && models && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
            // An array's "*count": Assimp reserves that many elements before reading them.
            const unsigned long long count = std::strtoull(std::string(s.substr(i + 1, 24)).c_str(), nullptr, 10);
            if (count > s.size())
                throw InputError(path, "not a readable FBX file (an array says " + std::to_string(count) + " elements, more than the file could hold)");
        } else if (c == '{' && ++depth > kMaxAssimpNesting) {
            too_deep(path, "scopes");
        } else if (c == '}') {
            --depth;
        }
    }
}

template <class T>
uint64_t read_le(std::string_view s, size_t at) {
    T v;
    std::memcpy(&v, s.data() + at, sizeof v);
    return uint64_t(v);
}

// A binary FBX record's array properties: Assimp sizes its buffer from the element count and
// copies (encoding 0) or inflates (1) the stored bytes into it, trusting both, in 32 bits.
void check_fbx_arrays(std::string_view s, size_t at, size_t end, const std::string& path) {
    while (at < end) {
        const char type = s[at++];
        const auto fixed = [&](size_t n) { at += n; };
        switch (type) {
            case 'C': fixed(1); break;
            case 'Y': fixed(2); break;
            case 'I': case 'F': fixed(4); break;
            case 'D': case 'L': fixed(8); break;
            case 'S': case 'R':
                if (at + 4 > end) return;
                at += 4 + read_le<uint32_t>(s, at);
                break;
            case 'f': case 'i': case 'd': case 'l': case 'b': {
                if (at + 12 > end) return;
                const uint64_t count = read_le<uint32_t>(s, at), encoding = read_le<uint32_t>(s, at + 4),
                               stored = read_le<uint32_t>(s, at + 8);
                const uint64_t bytes = count * (type == 'f' || type == 'i' ? 4 : type == 'b' ? 1 : 8);
                // 1032: deflate's largest ratio.
                if ((encoding == 0 && bytes != stored) || (encoding == 1 && (bytes > 1032 * stored + 64 || bytes >= (uint64_t(1) << 30))))
                    throw InputError(path, "not a readable FBX file (an array of " + std::to_string(count) + " elements stores " +
                                               std::to_string(stored) + " bytes)");
                at += 12 + stored;
                break;
            }
            default: return;  // Assimp's tokenizer refuses an unknown type
        }
    }
}

// Binary FBX: each record's nested records lie between its properties and its end offset
// (32-bit fields before version 7500, 64-bit from it). Walked without recursion; where the
// records stop making sense the walk stops, and Assimp's tokenizer refuses the file.
void check_fbx_records(std::string_view s, const std::string& path) {
    constexpr size_t kHeader = 27;
    if (s.size() < kHeader) return;
    const bool wide = read_le<uint32_t>(s, 23) >= 7500;
    const size_t head = wide ? 25 : 13;
    std::vector<uint64_t> ends;  // of the records we are inside
    std::string top;             // the name of the top-level record we are in
    int models = 0;
    size_t pos = kHeader;
    while (true) {
        while (!ends.empty() && pos >= ends.back()) ends.pop_back();
        if (pos + head > s.size()) return;
        const uint64_t end = wide ? read_le<uint64_t>(s, pos) : read_le<uint32_t>(s, pos);
        if (end == 0) {  // the null record closing a nested list, or the top level
            if (ends.empty()) return;
            pos += head;
            continue;
        }
        const uint64_t props = wide ? read_le<uint64_t>(s, pos + 16) : read_le<uint32_t>(s, pos + 8);
        const size_t name_length = uint8_t(s[pos + head - 1]);
        const uint64_t children = uint64_t(pos) + head + name_length + props;
        if (end <= pos || end > s.size() || props > s.size() || children > end) return;
        const std::string_view name = s.substr(pos + head, name_length);
        const uint64_t property_count = wide ? read_le<uint64_t>(s, pos + 8) : read_le<uint32_t>(s, pos + 4);
        if (name == "Layer" && property_count == 0) layer_without_index(path);
        check_fbx_arrays(s, pos + head + name_length, size_t(children), path);
        if (ends.empty()) top = name;
        else if (ends.size() == 1 && top == "Objects" && name == "Model" && ++models > kMaxAssimpModels) too_many_models(path);
        if (children < end) {
            ends.push_back(end);
            if (ends.size() > size_t(kMaxAssimpNesting)) too_deep(path, "records");
            pos = size_t(children);
        } else {
            pos = size_t(end);
        }
    }
}

}  // namespace

void precheck_for_assimp(std::string_view bytes, const std::string& ext, const std::string& path) {
    if (ext == ".fbx") {
        if (bytes.substr(0, 18) == "Kaydara FBX Binary") check_fbx_records(bytes, path);
        else check_braces(bytes, ";", path, true);
    } else if (ext == ".dae") {
        check_collada(bytes, path);
    } else if (ext == ".x") {
        if (bytes.size() >= 12 && bytes.substr(8, 4) == "txt ") check_braces(bytes, "//", path, false);  // "xof 0303txt 0032"
    }
}

}  // namespace rs
