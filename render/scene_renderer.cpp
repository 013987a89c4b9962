#include "render/scene_renderer.h"

#include "render/rig_drawing.h"
#include "render/widget_style.h"
#include "shader_sources.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rs {

SceneRenderer::SceneRenderer()
    : surface_(shader_mesh_vert_glsl, shader_mesh_frag_glsl), lines_(shader_line_vert_glsl, shader_line_frag_glsl) {
    s_view_proj_ = surface_.uniform("u_view_proj");
    s_model_ = surface_.uniform("u_model");
    s_eye_ = surface_.uniform("u_eye");
    s_color_ = surface_.uniform("u_color");
    l_view_proj_ = lines_.uniform("u_view_proj");
    s_skinned_ = surface_.uniform("u_skinned");
    s_dual_quaternion_ = surface_.uniform("u_dual_quaternion");
    s_material_ = surface_.uniform("u_material");
    s_factor_ = surface_.uniform("u_factor");
    s_textured_ = surface_.uniform("u_textured");
    s_base_color_ = surface_.uniform("u_base_color");
    // The joints' skinning matrices live in a uniform buffer: GL 3.3 guarantees 16 KB, which is
    // 256 matrices, where plain uniforms only guarantee 64.
    surface_.bind_uniform_block("Joints", 0);
    glGenBuffers(1, &joints_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, joints_ubo_);
    std::vector<glm::mat4> identity(256, glm::mat4(1.0f));
    glBufferData(GL_UNIFORM_BUFFER, identity.size() * sizeof(glm::mat4), identity.data(), GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, joints_ubo_);
    glVertexAttrib1f(4, -1.0f);  // no heat map unless a mesh uploads one
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> idx;
    make_sphere(12, 20, pos, idx);
    sphere_.upload(pos, pos, idx);  // a unit sphere's normals are its positions
}

SceneRenderer::~SceneRenderer() {
    if (joints_ubo_) glDeleteBuffers(1, &joints_ubo_);
}

std::vector<std::string> SceneRenderer::set_mesh(const Mesh& mesh) {
    mesh_.upload(mesh.positions, mesh.normals, mesh.indices);
    ghost_mesh_.upload(mesh.positions, mesh.normals, mesh.indices);
    mesh_.upload_uvs(mesh.uvs);
    primitives_ = mesh.primitives;
    return materials_.upload(mesh);
}

void SceneRenderer::draw_mesh(bool materials) {
    const bool any = materials && std::any_of(primitives_.begin(), primitives_.end(),
                                              [&](const Primitive& p) { return materials_.find(p.material); });
    if (!any) {  // one flat colour, as a mesh without materials always looked
        glUniform1i(s_material_, 0);
        mesh_.draw();
        return;
    }
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(s_base_color_, 0);
    for (const Primitive& p : primitives_) {
        const GpuMaterial* m = materials_.find(p.material);
        glUniform1i(s_material_, m ? 1 : 0);  // a primitive without a material keeps the flat colour
        if (m) {
            surface_.set(s_factor_, m->factor);
            glUniform1i(s_textured_, m->texture ? 1 : 0);
            glBindTexture(GL_TEXTURE_2D, m->texture);
        }
        mesh_.draw_range(p.first_index, p.index_count);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glUniform1i(s_material_, 0);  // the widget spheres use the same shader
    glUniform1i(s_textured_, 0);
}

void SceneRenderer::upload_joints(const std::vector<glm::mat4>& matrices) {
    const size_t n = std::min<size_t>(matrices.size(), 256);
    // Binding point 0 is context state: another renderer (a thumbnail's) may have taken it.
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, joints_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, joints_ubo_);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, n * sizeof(glm::mat4), matrices.data());
}

// Each skinning matrix as the unit dual quaternion of its rigid part, as the CPU's DQS makes it
// (core/skin/skinning.cpp): real q = the rotation, dual = 0.5 t q, in columns 0 and 1.
void SceneRenderer::upload_dual_quaternions(const std::vector<glm::mat4>& matrices) {
    duals_.resize(matrices.size());
    for (size_t j = 0; j < matrices.size(); ++j) {
        const glm::quat r = glm::normalize(glm::quat_cast(glm::mat3(matrices[j])));
        const glm::vec3 t(matrices[j][3]);
        const glm::quat d = 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * r);
        duals_[j] = glm::mat4(glm::vec4(r.x, r.y, r.z, r.w), glm::vec4(d.x, d.y, d.z, d.w), glm::vec4(0.0f), glm::vec4(0.0f));
    }
    upload_joints(duals_);
}

// The ghosts show only around the current mesh, never over it nor through an x-ray body: the
// mesh (its skin state still set) is drawn into depth alone at the nearest depth, 0, so every
// ghost fragment on its silhouette fails the depth test. Then the depth the mesh left is put back.
// The ghosts skin the rest mesh (ghost_mesh_): with DQS the current mesh's buffer holds the
// CPU-skinned vertices, which skinning again would move twice.
void SceneRenderer::draw_ghosts(const std::vector<GhostDraw>& ghosts, const DrawOptions& o) {
    if (!ghost_mesh_.has_skin()) return;  // the ghosts are GPU-skinned
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthFunc(GL_ALWAYS);
    glDepthRange(0.0, 0.0);
    mesh_.draw();
    glDepthRange(0.0, 1.0);
    glDepthFunc(GL_LESS);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);  // see-through: a ghost does not hide the ghosts drawn after it
    glUniform1i(s_material_, 0);
    glUniform1i(s_skinned_, 1);
    glUniform1i(s_dual_quaternion_, o.ghosts_dual_quaternion ? 1 : 0);
    for (const GhostDraw& g : ghosts) {
        if (!g.skin_matrices || g.skin_matrices->empty()) continue;
        if (o.ghosts_dual_quaternion) upload_dual_quaternions(*g.skin_matrices);
        else upload_joints(*g.skin_matrices);
        surface_.set(s_color_, g.color);
        ghost_mesh_.draw();
    }
    glUniform1i(s_dual_quaternion_, 0);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    if (o.xray) return;  // the x-ray mesh wrote no depth
    glUniform1i(s_skinned_, o.skin_matrices && !o.skin_matrices->empty() ? 1 : 0);
    if (o.skin_matrices && !o.skin_matrices->empty()) upload_joints(*o.skin_matrices);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    mesh_.draw();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void SceneRenderer::draw(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, int width, int height,
                         const DrawOptions& o) {
    glViewport(0, o.viewport_y, width, height);
    glClearColor(o.background.r, o.background.g, o.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the shader writes display values (shaders/mesh.frag.glsl)
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const glm::mat4 view_proj = camera.projection(float(width) / float(height)) * camera.view_matrix();

    if (o.show_grid) draw_grid(bounds, view_proj);

    surface_.use();
    surface_.set(s_view_proj_, view_proj);
    surface_.set(s_model_, glm::mat4(1.0f));
    surface_.set(s_eye_, camera.eye());
    glm::vec4 color = o.mesh_color;
    if (o.xray) {
        color.a = 0.35f;
        glDepthMask(GL_FALSE);  // a see-through surface must not hide what is behind it
    }
    surface_.set(s_color_, color);
    const bool skinned = o.skin_matrices && mesh_.has_skin() && !o.skin_matrices->empty();
    if (skinned) upload_joints(*o.skin_matrices);
    glUniform1i(s_skinned_, skinned ? 1 : 0);
    draw_mesh(o.materials);
    glDepthMask(GL_TRUE);
    if (o.ghosts && !o.ghosts->empty()) draw_ghosts(*o.ghosts, o);
    glUniform1i(s_skinned_, 0);

    if (o.rig && o.rig_state) {
        glClear(GL_DEPTH_BUFFER_BIT);  // controls and bones always over the body, as in every DCC
        static const std::vector<int> none;
        draw_rig(*o.rig, *o.rig_state, view_proj, o.selected_controls ? *o.selected_controls : none, o.control_looks);
    } else if (o.show_widgets) {
        if (o.xray) glClear(GL_DEPTH_BUFFER_BIT);  // widgets over the body, still sorted among themselves
        std::vector<int> selected = o.selected_widgets ? *o.selected_widgets : std::vector<int>{};
        if (o.selected_widget >= 0) selected.push_back(o.selected_widget);
        draw_widgets(widgets, bounds, camera, view_proj, selected);
        if (o.marks) draw_marks(*o.marks, bounds, camera, view_proj);
    }
    if (o.overlay && !o.overlay->empty()) draw_overlay(*o.overlay, view_proj);
}

void SceneRenderer::draw_marks(const WidgetMarks& marks, const Bounds& bounds, const Camera& camera, const glm::mat4& view_proj) {
    glClear(GL_DEPTH_BUFFER_BIT);  // marks over the widgets they mark
    batch_.clear();
    add_widget_marks(batch_, marks, camera, widget_radius(bounds, WidgetDef{}));
    lines_.use();
    lines_.set(l_view_proj_, view_proj);
    batch_.draw();
}

void SceneRenderer::draw_overlay(const std::vector<OverlayLine>& overlay, const glm::mat4& view_proj) {
    glClear(GL_DEPTH_BUFFER_BIT);  // handles over the controls, as in every DCC
    batch_.clear();
    for (const OverlayLine& l : overlay) batch_.add(l.a, l.b, l.color);
    lines_.use();
    lines_.set(l_view_proj_, view_proj);
    batch_.draw();
}

void SceneRenderer::draw_rig(const Rig& rig, const RigState& state, const glm::mat4& view_proj, const std::vector<int>& selected,
                             const std::vector<ControlLook>* looks) {
    batch_.clear();
    add_bones(batch_, rig, state);
    add_controls(batch_, rig, state, selected, looks);
    lines_.use();
    lines_.set(l_view_proj_, view_proj);
    glLineWidth(1.0f);
    batch_.draw();
}

void SceneRenderer::draw_grid(const Bounds& bounds, const glm::mat4& view_proj) {
    // Spacing: the power of ten nearest a tenth of the character's size, so the grid reads as
    // metres on a human and centimetres on a mouse.
    const glm::vec3 s = bounds.size();
    const float size = std::max({s.x, s.y, s.z, 1e-6f});
    const float step = std::pow(10.0f, std::round(std::log10(size * 0.1f)));
    const int n = int(std::ceil(size * 1.5f / step));
    const float y = bounds.min.y;
    const glm::vec3 c(0.0f, y, 0.0f);
    batch_.clear();
    for (int i = -n; i <= n; ++i) {
        const glm::vec4 col = i == 0 ? glm::vec4(0.45f, 0.45f, 0.48f, 1.0f) : glm::vec4(0.30f, 0.31f, 0.33f, 1.0f);
        batch_.add(c + glm::vec3(i * step, 0, -n * step), c + glm::vec3(i * step, 0, n * step), col);
        batch_.add(c + glm::vec3(-n * step, 0, i * step), c + glm::vec3(n * step, 0, i * step), col);
    }
    lines_.use();
    lines_.set(l_view_proj_, view_proj);
    batch_.draw();
}

void SceneRenderer::draw_widgets(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera,
                                 const glm::mat4& view_proj, const std::vector<int>& selected) {
    batch_.clear();
    for (size_t i = 0; i < widgets.size(); ++i) {
        const Widget& w = widgets.widgets[i];
        const int parent = widgets.find(w.def.parent);
        if (parent >= 0) batch_.add(w.position, widgets.widgets[parent].position, widget_colors::link);
        // The two rings: one horizontal, one facing front, slightly larger than the sphere.
        const float r = widget_radius(bounds, w.def) * 1.45f;
        const glm::vec4 ring = widget_color(widgets, int(i), std::find(selected.begin(), selected.end(), int(i)) != selected.end()) * glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
        batch_.add_circle(w.position, {1, 0, 0}, {0, 0, 1}, r, ring, 24);
        batch_.add_circle(w.position, {1, 0, 0}, {0, 1, 0}, r, ring, 24);
    }
    lines_.use();
    lines_.set(l_view_proj_, view_proj);
    batch_.draw();

    surface_.use();
    surface_.set(s_view_proj_, view_proj);
    surface_.set(s_eye_, camera.eye());
    for (size_t i = 0; i < widgets.size(); ++i) {
        const Widget& w = widgets.widgets[i];
        const float r = widget_radius(bounds, w.def);
        surface_.set(s_model_, glm::scale(glm::translate(glm::mat4(1.0f), w.position), glm::vec3(r)));
        surface_.set(s_color_, widget_color(widgets, int(i), std::find(selected.begin(), selected.end(), int(i)) != selected.end()));
        sphere_.draw();
    }
}

}  // namespace rs
