#include "core/io/collada_precheck.h"

#include "core/base/input_error.h"
#include "core/io/assimp_precheck.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vector>

namespace rs {

namespace {

void too_deep(const std::string& path, const char* what) {
    throw InputError(path, std::string(what) + " nested deeper than " + std::to_string(kMaxAssimpNesting) + " levels");
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The value of attribute `name` in the tag text `tag`, "" when absent.
std::string attribute(std::string_view tag, const char* name) {
    const std::string key = std::string(name) + "=";
    for (size_t at = tag.find(key); at != std::string_view::npos; at = tag.find(key, at + 1)) {
        if (at == 0 || !is_space(tag[at - 1]) || at + key.size() >= tag.size()) continue;
        const char quote = tag[at + key.size()];
        const size_t close = tag.find(quote, at + key.size() + 1);
        if (close == std::string_view::npos) return "";
        return std::string(tag.substr(at + key.size() + 1, close - at - key.size() - 1));
    }
    return "";
}

// Collada's node graph: nodes hold nodes and <instance_node url="#id"> references, which
// Assimp expands recursively. A cycle never ends, a long chain overflows the stack, and nodes
// instanced twice at every level grow exponentially: all refused, in one iterative pass.
struct ColladaNodes {
    std::map<std::string, int> id_to_index;
    std::vector<std::vector<int>> children;      // structural children
    std::vector<std::vector<std::string>> refs;  // instance_node targets
    std::vector<int> roots;                      // nodes not inside a node

    void check(const std::string& path) const {
        const size_t n = children.size();
        std::vector<std::vector<int>> out(n);
        for (size_t v = 0; v < n; ++v) {
            out[v] = children[v];
            for (const std::string& r : refs[v])
                if (const auto it = id_to_index.find(r); it != id_to_index.end()) out[v].push_back(it->second);
        }
        constexpr double kMaxExpanded = 1e6;
        std::vector<char> state(n, 0);  // 0 new, 1 on the path, 2 done
        std::vector<double> size(n, 1.0);
        std::vector<int> depth(n, 1);
        for (size_t start = 0; start < n; ++start) {
            if (state[start]) continue;
            std::vector<std::pair<int, size_t>> stack{{int(start), 0}};
            state[start] = 1;
            while (!stack.empty()) {
                auto& [v, next] = stack.back();
                if (next < out[v].size()) {
                    const int w = out[v][next++];
                    if (state[w] == 1) throw InputError(path, "the node tree instances itself (a cycle of <instance_node>)");
                    if (state[w] == 0) state[w] = 1, stack.push_back({w, 0});
                    continue;
                }
                for (int w : out[v]) size[v] += size[w], depth[v] = std::max(depth[v], depth[w] + 1);
                if (depth[v] > kMaxAssimpNesting) too_deep(path, "nodes (with their instances)");
                if (size[v] > kMaxExpanded) throw InputError(path, "the node tree expands to more than a million nodes");
                state[v] = 2;
                stack.pop_back();
            }
        }
    }
};

// Collada's <accessor>s: Assimp checks an index against the accessor's count but never the
// accessor against its array, so an accessor longer than its array reads past it.
struct ColladaAccessor {
    std::string source;
    long long count = 0, stride = 1, offset = 0, params = 0;
    std::string owner;  // the <source> it is in
};

// A skin's <vertex_weights>: Assimp indexes its per-vertex lists by the mesh's position index,
// its bones by the joint index and the weights by the weight index, none of them checked.
struct ColladaWeights {
    std::string geometry;            // the skin's source mesh
    long long count = 0;             // vertices with a list
    std::string joints, weights;     // the JOINT and WEIGHT <source>s
    long long max_joint = -1, max_weight = -1;
};

std::string without_hash(const std::string& url) { return url.empty() || url[0] != '#' ? url : url.substr(1); }

// The leading integers of the text's tokens, as Assimp's strtoul10 reads them (it stops, reading
// zeros, at the first token that does not start with a digit).
std::vector<long long> integers(std::string_view text) {
    std::vector<long long> out;
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && is_space(text[i])) ++i;
        if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) break;
        long long v = 0;
        for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) v = std::min(v * 10 + (text[i] - '0'), 1ll << 40);
        out.push_back(v);
        while (i < text.size() && !is_space(text[i])) ++i;
    }
    return out;
}

void check_weights(const std::vector<ColladaWeights>& skins, const std::vector<ColladaAccessor>& accessors,
                   const std::map<std::string, std::string>& positions, const std::string& path) {
    const auto count_of = [&](const std::string& source) -> long long {
        for (const ColladaAccessor& a : accessors)
            if (a.owner == source) return a.count;
        return -1;  // unresolved: Assimp refuses it
    };
    for (const ColladaWeights& w : skins) {
        const long long joints = count_of(w.joints), weights = count_of(w.weights);
        if (joints >= 0 && w.max_joint >= joints)
            throw InputError(path, "a skin's <v> uses joint " + std::to_string(w.max_joint) + " of " + std::to_string(joints));
        if (weights >= 0 && w.max_weight >= weights)
            throw InputError(path, "a skin's <v> uses weight " + std::to_string(w.max_weight) + " of " + std::to_string(weights));
        const auto mesh = positions.find(w.geometry);
        const long long vertices = mesh == positions.end() ? -1 : count_of(mesh->second);
        if (vertices > w.count)
            throw InputError(path, "a skin's <vertex_weights> has " + std::to_string(w.count) + " lists for " + std::to_string(vertices) +
                                       " positions");
    }
}

long long number_attribute(std::string_view tag, const char* name, long long fallback) {
    const std::string text = attribute(tag, name);
    return text.empty() ? fallback : std::strtoll(text.c_str(), nullptr, 10);
}

void check_accessors(const std::vector<ColladaAccessor>& accessors, const std::map<std::string, long long>& arrays,
                     const std::string& path) {
    for (const ColladaAccessor& a : accessors) {
        const auto array = arrays.find(a.source);
        if (array == arrays.end()) continue;  // Assimp refuses an unresolved source
        if (a.count < 0 || a.stride < 1 || a.offset < 0 || a.count > (1ll << 32) || a.stride > (1ll << 16))
            throw InputError(path, "the accessor of '" + a.source + "' has a negative or huge count, stride or offset");
        const long long needed = a.count == 0 ? 0 : a.offset + (a.count - 1) * a.stride + std::max(a.stride, a.params);
        if (needed > array->second)
            throw InputError(path, "the accessor of '" + a.source + "' reads " + std::to_string(needed) + " values, its array has " +
                                       std::to_string(array->second));
    }
}

}  // namespace

// Collada: element depth, the node graph, the accessors, and every <p> list made of integers
// (Assimp's strtol10 does not advance over anything else, and its loop runs until the text ends).
void check_collada(std::string_view s, const std::string& path) {
    int depth = 0, p_lists = 0;
    std::vector<std::string> open;  // element names
    std::vector<int> open_nodes;    // the <node> elements we are inside
    ColladaNodes nodes;
    std::map<std::string, long long> arrays;  // id -> its count
    std::vector<ColladaAccessor> accessors;
    std::vector<ColladaWeights> skins;
    std::map<std::string, std::string> positions;  // geometry id -> its POSITION source
    std::string source, geometry, skin;            // the <source>, <geometry> and <skin> we are in
    long long polylist = 0;                        // the last <polylist>'s count
    bool vcount = false;                           // and whether its <vcount> came
    for (size_t i = s.find('<'); i != std::string_view::npos; i = s.find('<', i + 1)) {
        const auto skip_to = [&](const char* close) {
            const size_t at = s.find(close, i);
            return at == std::string_view::npos ? s.size() : at + std::strlen(close) - 1;
        };
        if (s.compare(i, 4, "<!--") == 0) { i = skip_to("-->"); continue; }
        if (s.compare(i, 9, "<![CDATA[") == 0) { i = skip_to("]]>"); continue; }
        if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) { i = skip_to(">"); continue; }
        if (s.compare(i, 2, "</") == 0) {
            --depth;
            if (!open.empty()) {
                if (open.back() == "node" && !open_nodes.empty()) open_nodes.pop_back();
                open.pop_back();
            }
            continue;
        }
        size_t close = i + 1;  // the tag's '>', past quoted attribute values
        for (char quote = 0; close < s.size() && (quote || s[close] != '>'); ++close)
            if (s[close] == '"' || s[close] == '\'') quote = quote == s[close] ? 0 : quote ? quote : s[close];
        if (close >= s.size()) break;  // Assimp refuses the open tag
        const std::string_view tag = s.substr(i + 1, close - i - 1);
        const std::string name(tag.substr(0, std::min(tag.size(), tag.find_first_of(" \t\r\n/"))));
        const bool self_closing = s[close - 1] == '/';
        if (name == "node") {
            const int index = int(nodes.children.size());
            const std::string id = attribute(tag, "id");
            if (!id.empty()) nodes.id_to_index.emplace(id, index);
            nodes.children.emplace_back();
            nodes.refs.emplace_back();
            (open_nodes.empty() ? nodes.roots : nodes.children[open_nodes.back()]).push_back(index);
            if (!self_closing) open_nodes.push_back(index);
        } else if (name.size() > 6 && name.compare(name.size() - 6, 6, "_array") == 0) {
            // Assimp reserves the count before reading the values: a count the text cannot hold
            // (each value takes at least two bytes) is refused first.
            const long long count = std::max(0ll, number_attribute(tag, "count", 0));
            const size_t text = self_closing ? 0 : std::min(s.find('<', close), s.size()) - close - 1;
            if (count > static_cast<long long>(text / 2 + 1))
                throw InputError(path, "<" + name + "> '" + attribute(tag, "id") + "' says " + std::to_string(count) +
                                           " values, its text holds at most " + std::to_string(text / 2 + 1));
            arrays[attribute(tag, "id")] = count;
        } else if (name == "accessor") {
            accessors.push_back({without_hash(attribute(tag, "source")), number_attribute(tag, "count", 0),
                                 number_attribute(tag, "stride", 1), number_attribute(tag, "offset", 0), 0, source});
        } else if (name == "polylist") {
            polylist = number_attribute(tag, "count", 0), vcount = false;
        }
        if (name == "polylist" || name == "triangles" || name == "polygons" || name == "lines" || name == "linestrips" ||
            name == "tristrips" || name == "trifans") {
            // Assimp reserves room for the count's indices before reading them.
            if (number_attribute(tag, "count", 0) > static_cast<long long>(s.size()))
                throw InputError(path, "<" + name + "> says " + attribute(tag, "count") + " primitives, more than the file could hold");
        }
        if (name == "input" && number_attribute(tag, "offset", 0) > 255)  // Assimp reserves count * (offset + 1) indices
            throw InputError(path, "an <input> offset of " + attribute(tag, "offset") + " (more than 255)");
        if (name == "vcount") {
            vcount = true;
        } else if (name == "source") {
            source = attribute(tag, "id");
        } else if (name == "geometry") {
            geometry = attribute(tag, "id");
        } else if (name == "skin") {
            skin = without_hash(attribute(tag, "source"));
        } else if (name == "vertex_weights") {
            ColladaWeights w;
            w.geometry = skin;
            w.count = number_attribute(tag, "count", 0);
            if (w.count < 0 || w.count > static_cast<long long>(s.size()))  // Assimp allocates a list per vertex first
                throw InputError(path, "a skin's <vertex_weights> count " + std::to_string(w.count) + " is more than the file could hold");
            skins.push_back(w);
        } else if (name == "input" && !open.empty() && open.back() == "vertex_weights" && !skins.empty()) {
            const std::string semantic = attribute(tag, "semantic");
            if (semantic == "JOINT") skins.back().joints = without_hash(attribute(tag, "source"));
            if (semantic == "WEIGHT") skins.back().weights = without_hash(attribute(tag, "source"));
        } else if (name == "input" && !open.empty() && open.back() == "vertices" && attribute(tag, "semantic") == "POSITION") {
            positions[geometry] = without_hash(attribute(tag, "source"));
        } else if (name == "v" && !self_closing && !open.empty() && open.back() == "vertex_weights" && !skins.empty()) {
            const std::vector<long long> v = integers(s.substr(close + 1, std::min(s.find('<', close), s.size()) - close - 1));
            for (size_t k = 0; k < v.size(); ++k) {
                long long& most = k % 2 ? skins.back().max_weight : skins.back().max_joint;
                most = std::max(most, v[k]);
            }
        } else if (name == "param" && !open.empty() && open.back() == "accessor") {
            ++accessors.back().params;
        } else if (name == "instance_node" && !open_nodes.empty()) {
            const std::string url = attribute(tag, "url");
            nodes.refs[open_nodes.back()].push_back(url.empty() || url[0] != '#' ? url : url.substr(1));
        }
        if (!self_closing) {
            open.push_back(name);
            if (++depth > kMaxAssimpNesting) too_deep(path, "XML elements");
        }
        if (name == "p" && !self_closing) {
            ++p_lists;
            // A polygon list's sizes come first: without them Assimp reads sizes past an empty list.
            if (open.size() >= 2 && open[open.size() - 2] == "polylist" && polylist > 0 && !vcount)
                throw InputError(path, "not a readable Collada file (<p> list " + std::to_string(p_lists) + " is in a <polylist> without a <vcount> before it)");
            const size_t text_end = std::min(s.find('<', close), s.size());
            for (size_t k = close + 1; k < text_end; ++k)
                if (!is_space(s[k]) && !std::isdigit(static_cast<unsigned char>(s[k])) && s[k] != '-' && s[k] != '+')
                    throw InputError(path, "not a readable Collada file (<p> list " + std::to_string(p_lists) + " holds '" +
                                               std::string(1, s[k]) + "', not an index)");
        }
        i = close;
    }
    nodes.check(path);
    check_accessors(accessors, arrays, path);
    check_weights(skins, accessors, positions, path);
}

}  // namespace rs
