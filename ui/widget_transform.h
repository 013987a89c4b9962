// Turning and scaling widget groups from the keyboard, as Blender's R and S (issue #17): R turns
// the selection (with the widgets below it while children follow) about the active widget's
// parent, around the view axis, by the cursor's turn about the parent on screen; S scales the
// same widgets' offsets from the parent by the cursor's distance to it (a chain made longer or
// shorter). A click or Enter keeps it as one undo step; Esc or a right click puts it back.
// Mirrored partners follow, as in every widget edit.
#pragma once
#include "core/document/document.h"
#include "render/camera.h"
#include "ui/view_state.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rs {

class WidgetTransform {
public:
    enum class Mode { None, Rotate, Scale };
    bool active() const { return mode_ != Mode::None; }

    // Starts with the cursor at `mouse`; false (and a status message) without a selection, or
    // for turning, when the active widget has no parent.
    bool begin(Mode mode, Document& doc, const ViewState& view, glm::vec2 mouse, int width, int height);
    void update(Document& doc, glm::vec2 mouse);  // live, as the cursor moves
    void finish(Document& doc, bool keep);

private:
    Mode mode_ = Mode::None;
    std::vector<int> moving_;
    glm::vec3 pivot_{0.0f}, axis_{0.0f};
    glm::vec2 pivot_screen_{0.0f}, start_{0.0f};
    float last_angle_ = 0.0f, turned_ = 0.0f, factor_ = 1.0f;
    std::string pivot_name_;
};

}  // namespace rs
