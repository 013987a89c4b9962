#include "core/teach/graph_svg.h"

#include "core/base/atomic_write.h"

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

constexpr float kColumn = 250.0f, kBoxWidth = 220.0f, kRow = 18.0f, kBoxHeight = 15.0f, kTop = 40.0f, kLeft = 20.0f;

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

}  // namespace

std::string rig_graph_svg(const Rig& rig, const RigGraph& graph, const ControlPath* path) {
    // Where each node's box is: its layer's column, its place in that column.
    std::vector<float> x(rig.nodes.size(), 0.0f), y(rig.nodes.size(), 0.0f);
    size_t rows = 0;
    for (size_t layer = 0; layer < 4; ++layer) {
        const std::vector<int>& nodes = graph.by_layer[layer];
        for (size_t k = 0; k < nodes.size(); ++k) {
            x[size_t(nodes[k])] = kLeft + float(layer) * kColumn;
            y[size_t(nodes[k])] = kTop + float(k) * kRow;
        }
        rows = std::max(rows, nodes.size());
    }
    std::vector<char> on_path(rig.nodes.size(), 0);
    if (path)
        for (int n : path->nodes) on_path[size_t(n)] = 1;
    const float width = kLeft * 2.0f + 4.0f * kColumn, height = kTop + float(rows) * kRow + kLeft;
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(width) + "\" height=\"" + number(height) +
                    "\" font-family=\"monospace\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"#33363b\"/>\n";
    static const char* kTitles[4] = {"ORG (guides)", "MCH (mechanism)", "DEF (deform)", "CTRL (controls)"};
    for (size_t layer = 0; layer < 4; ++layer)
        s += "<text x=\"" + number(kLeft + float(layer) * kColumn) + "\" y=\"24\" fill=\"#c8c8d0\">" + kTitles[layer] + " (" +
             std::to_string(graph.by_layer[layer].size()) + ")</text>\n";
    // Edges first, under the boxes: from an input's right side to the node's left side.
    for (size_t n = 0; n < rig.nodes.size(); ++n)
        for (int in : graph.inputs[n]) {
            const bool hot = on_path[n] && on_path[size_t(in)];
            s += "<line class=\"" + std::string(hot ? "path" : "edge") + "\" x1=\"" + number(x[size_t(in)] + kBoxWidth) + "\" y1=\"" +
                 number(y[size_t(in)] + kBoxHeight * 0.5f) + "\" x2=\"" + number(x[n]) + "\" y2=\"" + number(y[n] + kBoxHeight * 0.5f) +
                 "\" stroke=\"" + (hot ? "#ffd23c" : "#6a6d75") + "\" stroke-width=\"" + (hot ? "1.5" : "0.5") + "\"/>\n";
        }
    for (const int n : graph.order) {
        const bool hot = on_path[size_t(n)];
        s += "<g class=\"" + std::string(hot ? "node path" : "node") + "\"><rect x=\"" + number(x[size_t(n)]) + "\" y=\"" +
             number(y[size_t(n)]) + "\" width=\"" + number(kBoxWidth) + "\" height=\"" + number(kBoxHeight) + "\" fill=\"" +
             (hot ? "#5a4a10" : "#25272b") + "\" stroke=\"" + (hot ? "#ffd23c" : "#50535a") + "\"/><text x=\"" +
             number(x[size_t(n)] + 4.0f) + "\" y=\"" + number(y[size_t(n)] + 11.5f) + "\" fill=\"" + (hot ? "#ffd23c" : "#dcdce2") +
             "\">" + escaped(rig.nodes[size_t(n)].name) + "</text><title>" + escaped(node_description(rig, graph, n)) +
             "</title></g>\n";
    }
    return s + "</svg>\n";
}

void save_rig_graph_svg(const Rig& rig, const RigGraph& graph, const ControlPath* path, const std::string& file) {
    write_file_atomic(file, rig_graph_svg(rig, graph, path));
}

}  // namespace rs
