// Draws what core holds: the shaded character (optionally see-through), the ground grid, and
// the widget guides. Holds GPU copies only; the scene stays in core.
#pragma once
#include "core/mesh/mesh.h"
#include "core/rig/rig.h"
#include "core/widgets/widget_set.h"
#include "render/camera.h"
#include "render/gpu_materials.h"
#include "render/gpu_mesh.h"
#include "render/line_batch.h"
#include "render/rig_drawing.h"
#include "render/shader.h"
#include "render/widget_marks.h"

namespace rs {

// A line drawn over everything (manipulator handles).
struct OverlayLine {
    glm::vec3 a, b;
    glm::vec4 color;
};

// A ghost of the mesh (the onion skin): the mesh GPU-skinned by other matrices, one flat
// see-through colour, drawn only where the current mesh is not, so the current pose stays in front.
struct GhostDraw {
    const std::vector<glm::mat4>* skin_matrices = nullptr;
    glm::vec4 color{1.0f};
};

struct DrawOptions {
    const Rig* rig = nullptr;            // when set: bones and control curves instead of widgets
    const RigState* rig_state = nullptr;
    const std::vector<int>* selected_controls = nullptr;
    const std::vector<OverlayLine>* overlay = nullptr;
    const std::vector<glm::mat4>* skin_matrices = nullptr;  // per joint: GPU-skin the mesh
    const std::vector<GhostDraw>* ghosts = nullptr;         // needs the mesh's skin uploaded
    bool ghosts_dual_quaternion = false;  // the ghosts skinned by DQS on the GPU (as the CPU-skinned mesh), else LBS
    bool xray = true;          // see-through mesh; widgets drawn over it
    bool show_widgets = true;
    bool show_grid = true;
    bool materials = true;     // each primitive's base colour and texture; off: mesh_color
    int selected_widget = -1;
    const WidgetMarks* marks = nullptr;  // low-confidence rings, markers (over the widgets)
    const std::vector<int>* selected_widgets = nullptr;  // a multiple selection, highlighted too
    const std::vector<ControlLook>* control_looks = nullptr;  // per control: dimmed or hidden (IK/FK)
    glm::vec4 mesh_color{0.72f, 0.74f, 0.78f, 1.0f};
    glm::vec3 background{0.20f, 0.21f, 0.23f};
    int viewport_y = 0;  // GL pixels under the 3D view (the timeline's and status bar's height)
};

class SceneRenderer {
public:
    SceneRenderer();  // needs a current GL 3.3 core context
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Upload once per loaded mesh. Returns one line per texture that cannot be shown (its
    // materials then show their colour factor), for the caller to report once.
    std::vector<std::string> set_mesh(const Mesh& mesh);
    void set_skin(const SkinWeights& weights) {
        mesh_.upload_skin(weights);
        ghost_mesh_.upload_skin(weights);
    }
    void set_heat(const std::vector<float>& heat) { mesh_.upload_heat(heat); }  // empty: off
    // The mesh as skinned on the CPU (dual quaternions): draw it with skin_matrices unset.
    void set_vertices(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals) {
        mesh_.update_vertices(positions, normals);
    }
    // Draws into the bound framebuffer's viewport (x, y, width, height in GL pixels).
    void draw(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, int width, int height,
              const DrawOptions& options);

private:
    void draw_mesh(bool materials);  // the surface shader in use, its colour and opacity set
    void upload_joints(const std::vector<glm::mat4>& matrices);
    void upload_dual_quaternions(const std::vector<glm::mat4>& matrices);  // for the shader's DQS
    void draw_ghosts(const std::vector<GhostDraw>& ghosts, const DrawOptions& o);
    void draw_rig(const Rig& rig, const RigState& state, const glm::mat4& view_proj, const std::vector<int>& selected,
                  const std::vector<ControlLook>* looks);
    void draw_overlay(const std::vector<OverlayLine>& lines, const glm::mat4& view_proj);
    void draw_marks(const WidgetMarks& marks, const Bounds& bounds, const Camera& camera, const glm::mat4& view_proj);
    void draw_grid(const Bounds& bounds, const glm::mat4& view_proj);
    void draw_widgets(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera,
                      const glm::mat4& view_proj, const std::vector<int>& selected);

    ShaderProgram surface_, lines_;
    GLint s_view_proj_, s_model_, s_eye_, s_color_, s_skinned_, l_view_proj_;
    GLint s_material_, s_factor_, s_textured_, s_base_color_, s_dual_quaternion_;
    std::vector<glm::mat4> duals_;  // the dual quaternions uploaded, two columns per joint (kept to not allocate per frame)
    GLuint joints_ubo_ = 0;  // 256 mat4, std140, binding point 0
    GpuMesh mesh_, sphere_;
    GpuMesh ghost_mesh_;  // the rest mesh, never replaced by CPU-skinned vertices: the ghosts skin it on the GPU
    GpuMaterials materials_;
    std::vector<Primitive> primitives_;  // the mesh's index runs, each with its material
    LineBatch batch_;
};

}  // namespace rs
