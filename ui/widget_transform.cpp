#include "ui/widget_transform.h"

#include "core/widgets/widget_groups.h"
#include "ui/widget_selection.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {

namespace {

// The cursor's angle about `centre` on screen, counter-clockwise with y up: a positive turn
// about an axis pointing at the eye.
float screen_angle(glm::vec2 centre, glm::vec2 p) { return std::atan2(-(p.y - centre.y), p.x - centre.x); }

}  // namespace

bool WidgetTransform::begin(Mode mode, Document& doc, const ViewState& view, glm::vec2 mouse, int width, int height) {
    const WidgetSet& set = doc.widgets();
    const std::vector<int> selection = selected_widgets(view, set);
    if (selection.empty()) {
        doc.show_status("Select widgets first: R turns them about the active one's parent, S scales them from it");
        return false;
    }
    const Widget& active = set.widgets[view.selected_widget];
    const int parent = set.find(active.def.parent);
    if (mode == Mode::Rotate && parent < 0) {
        doc.show_status(active.def.name + " has no parent to turn about");
        return false;
    }
    const int pivot = parent >= 0 ? parent : view.selected_widget;
    moving_ = widgets_to_move(set, selection, view.children_follow);
    moving_.erase(std::remove(moving_.begin(), moving_.end(), pivot), moving_.end());
    pivot_ = set.widgets[pivot].position;
    pivot_name_ = set.widgets[pivot].def.name;
    axis_ = glm::normalize(view.camera.eye() - view.camera.target);  // the view axis, towards the eye
    pivot_screen_ = glm::vec2(view.camera.project(pivot_, width, height));
    start_ = mouse;
    last_angle_ = screen_angle(pivot_screen_, mouse);
    turned_ = 0.0f;
    factor_ = 1.0f;
    mode_ = mode;
    doc.begin_edit();
    update(doc, mouse);
    return true;
}

void WidgetTransform::update(Document& doc, glm::vec2 mouse) {
    if (!active()) return;
    glm::mat4 m(1.0f);
    char what[160];
    if (mode_ == Mode::Rotate) {
        // Accumulated frame to frame, so a turn can pass half a turn.
        const float angle = screen_angle(pivot_screen_, mouse);
        float step = angle - last_angle_;
        step -= 2.0f * float(M_PI) * std::round(step / (2.0f * float(M_PI)));
        last_angle_ = angle;
        turned_ += step;
        m = glm::translate(glm::mat4(1.0f), pivot_) * glm::rotate(glm::mat4(1.0f), turned_, axis_) *
            glm::translate(glm::mat4(1.0f), -pivot_);
        std::snprintf(what, sizeof what, "Turn about %s: %.1f degrees", pivot_name_.c_str(), glm::degrees(turned_));
    } else {
        factor_ = std::max(glm::length(mouse - pivot_screen_), 1.0f) / std::max(glm::length(start_ - pivot_screen_), 1.0f);
        m = glm::translate(glm::mat4(1.0f), pivot_) * glm::scale(glm::mat4(1.0f), glm::vec3(factor_)) *
            glm::translate(glm::mat4(1.0f), -pivot_);
        std::snprintf(what, sizeof what, "Scale from %s: x%.3f", pivot_name_.c_str(), factor_);
    }
    doc.transform_widgets(moving_, m);
    doc.show_status(std::string(what) + " (click or Enter keeps it, Esc puts it back)");
}

void WidgetTransform::finish(Document& doc, bool keep) {
    if (!active()) return;
    char what[160];
    if (mode_ == Mode::Rotate)
        std::snprintf(what, sizeof what, "Turned %zu widgets by %.1f degrees about %s", moving_.size(), glm::degrees(turned_), pivot_name_.c_str());
    else
        std::snprintf(what, sizeof what, "Scaled %zu widgets by %.3f from %s", moving_.size(), factor_, pivot_name_.c_str());
    mode_ = Mode::None;
    if (keep) {
        doc.end_edit();
        doc.report(what);
    } else {
        doc.cancel_edit();
        doc.report("Put back");
    }
}

}  // namespace rs
