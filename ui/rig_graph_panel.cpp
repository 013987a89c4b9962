#include "ui/rig_graph_panel.h"

#include "core/teach/graph_svg.h"
#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>

namespace rs {

namespace {

void follow(const Document& doc, TeachView& teach) {
    const Rig& rig = *doc.rig();
    if (teach.graph_rig != doc.revisions().rig || teach.graph.order.size() != rig.nodes.size()) {
        teach.graph = build_rig_graph(rig);
        teach.graph_rig = doc.revisions().rig;
        teach.path_pose = 0;
        teach.highlight_node = -1;
    }
    if (teach.path_pose != doc.revisions().pose || teach.path_control != doc.active_control()) {
        teach.path = control_path(rig, doc.pose(), doc.rig_state(), doc.active_control(), doc.teach_options());
        teach.path_pose = doc.revisions().pose;
        teach.path_control = doc.active_control();
        teach.path_scroll = true;
    }
}

}  // namespace

void draw_rig_graph_panel(Document& doc, TeachView& teach) {
    if (!teach.graph_open || !doc.rig_mode()) return;
    follow(doc, teach);
    const Rig& rig = *doc.rig();
    ImGui::SetNextWindowSize(ImVec2(660, 275), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(318, 495), ImGuiCond_FirstUseEver);  // below Explain
    if (!ImGui::Begin("Rig graph (G)", &teach.graph_open)) {
        ImGui::End();
        return;
    }
    ImGui::Text("%zu nodes, %zu steps; the active control moves %zu nodes and %zu deform joints", rig.nodes.size(),
                rig.steps.size(), teach.path.nodes.size(), teach.path.deform_joints.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("Export SVG")) {  // beside the project: MESH_STEM_rig_graph.svg
        std::string file = doc.suggested_save_path();
        const size_t ext = file.rfind(".rig.json");
        file = (ext == std::string::npos ? file : file.substr(0, ext)) + "_rig_graph.svg";
        try {
            save_rig_graph_svg(rig, teach.graph, &teach.path, file);
            doc.report("Saved the rig graph to " + file);
        } catch (const std::exception& e) {
            doc.report(e.what(), true);
        }
    }
    test_hook_item("button:ExportSVG");
    const auto on_path = [&](int node) { return std::find(teach.path.nodes.begin(), teach.path.nodes.end(), node) != teach.path.nodes.end(); };
    static const char* kTitles[4] = {"ORG (guides)", "MCH (mechanism)", "DEF (deform)", "CTRL (controls)"};
    int hovered = -1;
    const float column = (ImGui::GetContentRegionAvail().x - 3.0f * ImGui::GetStyle().ItemSpacing.x) / 4.0f;
    for (int layer = 0; layer < 4; ++layer) {
        if (layer) ImGui::SameLine();
        ImGui::BeginGroup();  // the title stays above the column's scrolling list
        ImGui::TextDisabled("%s: %zu", kTitles[layer], teach.graph.by_layer[size_t(layer)].size());
        ImGui::BeginChild(kTitles[layer], ImVec2(column, 0.0f), true);
        bool scrolled = false;
        for (int node : teach.graph.by_layer[size_t(layer)]) {
            const RigNode& n = rig.nodes[size_t(node)];
            const bool path = on_path(node);
            if (path) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.85f, 0.2f, 1.0f));
            ImGui::PushID(node);
            const bool selected = n.control >= 0 && n.control == doc.active_control();
            if (ImGui::Selectable(n.name.c_str(), selected || node == teach.highlight_node)) {
                if (n.control >= 0) doc.select_control(n.control);
                teach.highlight_node = node;
            }
            if (ImGui::IsItemHovered()) {
                hovered = node;
                ImGui::SetTooltip("%s", node_description(rig, teach.graph, node).c_str());
            }
            // A new path comes into view: each column scrolls to its first node on it.
            if (path && teach.path_scroll && !scrolled) {
                ImGui::SetScrollHereY(0.2f);
                scrolled = true;
            }
            test_hook_item("graph:" + n.name);
            ImGui::PopID();
            if (path) ImGui::PopStyleColor();
        }
        ImGui::EndChild();
        ImGui::EndGroup();
    }
    teach.path_scroll = false;
    if (hovered >= 0) test_hook("graph-hover", node_description(rig, teach.graph, hovered));
    ImGui::End();
}

}  // namespace rs
