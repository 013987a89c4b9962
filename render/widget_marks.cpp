#include "render/widget_marks.h"

namespace rs {

void add_widget_marks(LineBatch& batch, const WidgetMarks& marks, const Camera& camera, float radius) {
    const glm::mat4 view = camera.view_matrix();
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
    for (const glm::vec3& p : marks.low_confidence)
        for (float k : {2.1f, 2.2f, 2.3f}) batch.add_circle(p, right, up, k * radius, mark_colors::low_confidence, 32);
    for (size_t i = 0; i < marks.markers.size(); ++i) {
        const glm::vec3& p = marks.markers[i];
        const glm::vec4 c = int(i) == marks.active_marker ? mark_colors::marker_active : mark_colors::marker;
        for (float k : {2.4f, 2.5f, 2.6f}) {  // a diamond (a circle of four segments turned 45 degrees)
            const float r = k * radius;
            const glm::vec3 pts[4] = {p + right * r, p + up * r, p - right * r, p - up * r};
            for (int s = 0; s < 4; ++s) batch.add(pts[s], pts[(s + 1) % 4], c);
        }
        batch.add(p - right * (1.6f * radius), p + right * (1.6f * radius), c);  // and a cross inside
        batch.add(p - up * (1.6f * radius), p + up * (1.6f * radius), c);
    }
}

}  // namespace rs
