#include "ui/paint_mode.h"

#include "core/skin/skinning.h"
#include "ui/test_hooks.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace rs {

namespace {
constexpr float kSpacing = 0.25f;  // a new dab each quarter radius the cursor moves on the surface
}

void PaintMode::shown_surface(const Document& doc) {
    const Mesh& mesh = doc.scene().mesh;
    const bool rest = show_rest || !doc.weights() || doc.skin_matrices().empty();
    if (rest == shown_rest_ && doc.revisions().pose == shown_pose_ && doc.revisions().weights == shown_weights_ &&
        shown_positions_.size() == mesh.vertex_count())
        return;
    shown_rest_ = rest, shown_pose_ = doc.revisions().pose, shown_weights_ = doc.revisions().weights;
    if (rest) {
        shown_positions_ = mesh.positions, shown_normals_ = mesh.normals;
    } else if (doc.dual_quaternion()) {
        shown_positions_ = doc.skinned_positions(), shown_normals_ = doc.skinned_normals();
    } else {  // as the vertex shader skins it
        shown_positions_.resize(mesh.vertex_count());
        shown_normals_.resize(mesh.normals.size());
        skin_linear(*doc.weights(), doc.skin_matrices(), mesh.positions, mesh.normals, shown_positions_, shown_normals_);
    }
}

void PaintMode::update_hit(Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height) {
    shown_surface(doc);
    ray_ = camera.pixel_ray(mouse.x, mouse.y, width, height);
    hit_ = pick_surface(shown_positions_, doc.scene().mesh.indices, ray_);
    if (hit_) last_radius_ = radius_pixels * camera.pixel_size_at(hit_->point, height);
}

void PaintMode::dab(Document& doc, const Camera& camera, int height) {
    if (!hit_) return;
    Brush b = brush;
    b.radius = radius_pixels * camera.pixel_size_at(hit_->point, height);
    Dab d;
    d.centre = point_on(*hit_, doc.scene().mesh.positions, doc.scene().mesh.indices);  // rest space
    d.joint = doc.heat_joint();
    if (front_only) d.view = ray_.direction, d.normals = &shown_normals_;
    doc.paint_dab(b, d);
    last_dab_ = d.centre;
}

bool PaintMode::handle_mouse(Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!stroking_ && io.KeyAlt) return false;  // Maya camera
    update_hit(doc, camera, mouse, width, height);
    if (stroking_) {
        if (ImGui::IsMouseDown(0)) {
            if (hit_) {
                const glm::vec3 at = point_on(*hit_, doc.scene().mesh.positions, doc.scene().mesh.indices);
                if (glm::length(at - last_dab_) >= kSpacing * last_radius_) dab(doc, camera, height);
            }
        } else {
            doc.end_stroke();
            stroking_ = false;
        }
        return true;
    }
    if (!ImGui::IsMouseClicked(0)) return false;
    if (io.KeyShift) {  // the joint with most weight under the cursor
        if (hit_) {
            const int j = doc.heaviest_joint(int(nearest_corner(*hit_, doc.scene().mesh.indices)));
            if (j >= 0) {
                doc.show_heat(j);
                doc.report("Painting the weights of " + doc.joint_names()[size_t(j)]);
            }
        }
        return true;
    }
    if (doc.heat_joint() < 0 && brush.tool != BrushTool::Blur) {
        doc.report("Paint Weights: pick a joint first (Shift+click the mesh, or its (weights) entry in the outliner)", true);
        return true;
    }
    if (!hit_ || !doc.can_paint()) return true;
    stroking_ = true;
    doc.begin_stroke();
    dab(doc, camera, height);
    return true;
}

void PaintMode::handle_keys(Document& doc) {
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_V)) {
        show_rest = !show_rest;
        doc.show_status(show_rest ? "Paint Weights: the rest pose (V shows the pose)" : "Paint Weights: the current pose (V shows the rest pose)");
    }
    if (pressed(GLFW_KEY_LEFT_BRACKET)) radius_pixels = std::max(4.0f, radius_pixels / 1.25f);
    if (pressed(GLFW_KEY_RIGHT_BRACKET)) radius_pixels = std::min(400.0f, radius_pixels * 1.25f);
}

void PaintMode::draw_cursor(const Document& doc, const Camera& camera, int width, int height) const {
    if (!hit_ || !doc.paint_mode()) return;
    // The circle on the surface: in the hit triangle's plane, its radius the brush's.
    const glm::vec3 n = hit_->normal;
    const glm::vec3 t = glm::normalize(glm::cross(n, std::fabs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 b = glm::cross(n, t);
    ImVec2 points[48];
    for (int i = 0; i < 48; ++i) {
        const float a = 6.2831853f * float(i) / 48.0f;
        const glm::vec3 s = camera.project(hit_->point + last_radius_ * (std::cos(a) * t + std::sin(a) * b), width, height);
        points[i] = ImVec2(s.x, s.y);
    }
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw->AddPolyline(points, 48, IM_COL32(255, 255, 255, 220), ImDrawFlags_Closed, 1.5f);
    const glm::vec3 c = camera.project(hit_->point, width, height);
    draw->AddCircleFilled(ImVec2(c.x, c.y), 2.0f, IM_COL32(255, 255, 255, 220));
}

void PaintMode::draw_panel(Document& doc) {
    ImGui::TextUnformatted("Paint Weights (P leaves)");
    const int joint = doc.heat_joint();
    const std::vector<std::string> names = doc.joint_names();
    ImGui::Text("Joint: %s", joint >= 0 && size_t(joint) < names.size() ? names[size_t(joint)].c_str() : "(Shift+click the mesh)");
    if (!doc.can_paint()) ImGui::TextUnformatted("(the weights are still computing)");
    const char* tools[] = {"Add", "Subtract", "Replace", "Smooth", "Blur joints"};
    int tool = int(brush.tool);
    for (int i = 0; i < 5; ++i) {
        if (i % 3) ImGui::SameLine();  // three a row: the panel is narrow
        if (ImGui::RadioButton(tools[i], tool == i)) brush.tool = BrushTool(i);
        test_hook_item(std::string("paint-tool:") + tools[i]);
    }
    ImGui::SliderFloat("Radius px", &radius_pixels, 4.0f, 400.0f, "%.0f");
    ImGui::SliderFloat("Strength", &brush.strength, 0.0f, 1.0f, "%.2f");
    if (brush.tool == BrushTool::Replace) ImGui::SliderFloat("Value", &brush.value, 0.0f, 1.0f, "%.2f");
    const char* falloffs[] = {"Smooth", "Linear", "Constant"};
    int falloff = int(brush.falloff);
    if (ImGui::Combo("Falloff", &falloff, falloffs, 3)) brush.falloff = Falloff(falloff);
    ImGui::Checkbox("Front only", &front_only);
    ImGui::SameLine();
    ImGui::Checkbox("X-mirror", &brush.x_mirror);
    ImGui::SameLine();
    ImGui::Checkbox("Rest (V)", &show_rest);
    if (joint >= 0) {
        bool locked = doc.joint_locked(joint);
        if (ImGui::Checkbox("Lock the joint", &locked)) doc.set_joint_locked(joint, locked);
    }
    ImGui::Separator();
    if (ImGui::Button("Smooth joint")) doc.smooth_joint_weights(joint);
    test_hook_item("button:SmoothJoint");
    ImGui::SameLine();
    if (ImGui::Button("Re-heat joint")) doc.reheat_joint(joint, reheat_blend);
    test_hook_item("button:ReheatJoint");
    ImGui::SliderFloat("Blend", &reheat_blend, 0.0f, 1.0f, "%.2f");
    if (ImGui::Button("Mirror L -> R")) doc.mirror_weights(true);
    ImGui::SameLine();
    if (ImGui::Button("Mirror R -> L")) doc.mirror_weights(false);
    if (ImGui::Button("Prune below")) doc.prune_weights(prune_threshold);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("##prune", &prune_threshold, 0.0f, 0.25f, "%.3f");
    if (ImGui::Button("Reset to automatic")) doc.reset_weights();
    test_hook_item("button:ResetWeights");
}

}  // namespace rs
