// The Paint Weights mode of the viewport (rig mode, P): the brush under the cursor on the mesh
// as shown (posed, so a user can bend the elbow and paint the crease; V shows the rest pose),
// its circle on the surface, strokes as the document's undo steps, Shift+click to pick the
// joint with most weight under the cursor, and the panel of brushes and commands. View state
// only: the weights live in the Document (core/document/document_paint.h).
#pragma once
#include "core/document/document.h"
#include "core/skin/paint_pick.h"
#include "render/camera.h"

#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace rs {

class PaintMode {
public:
    Brush brush;                 // brush.radius is set per dab from radius_pixels
    float radius_pixels = 40.0f; // on screen, at the surface under the cursor
    bool front_only = true;      // off: through the mesh (x-ray)
    bool show_rest = false;      // V: the rest pose instead of the current one (the pose stays)
    float prune_threshold = 0.05f;
    float reheat_blend = 1.0f;   // 0..1

    bool stroking() const { return stroking_; }
    // The viewport's mouse in Paint Weights: a left drag paints the heat map's joint, Shift+click
    // picks the joint under the cursor. True when it used the mouse (camera buttons and Alt are
    // left to the caller).
    bool handle_mouse(Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height);
    void handle_keys(Document& doc);          // V, [ and ]
    void draw_panel(Document& doc);           // brushes, commands (the rig side panel)
    void draw_cursor(const Document& doc, const Camera& camera, int width, int height) const;  // the brush circle

private:
    void update_hit(Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height);
    void dab(Document& doc, const Camera& camera, int height);
    void shown_surface(const Document& doc);  // the positions and normals drawn now

    std::vector<glm::vec3> shown_positions_, shown_normals_;
    uint64_t shown_pose_ = ~0ull, shown_weights_ = ~0ull;
    bool shown_rest_ = false;
    std::optional<SurfaceHit> hit_;
    Ray ray_;
    bool stroking_ = false;
    glm::vec3 last_dab_{0.0f};
    float last_radius_ = 0.0f;
};

}  // namespace rs
