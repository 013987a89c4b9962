#include "ui/widget_picking.h"

#include "core/geom/ray.h"
#include "render/widget_style.h"

#include <algorithm>
#include <cmath>

namespace rs {

std::vector<int> widgets_under(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, glm::vec2 pixel,
                               int width, int height, float min_pixels) {
    struct Hit {
        int index;
        bool pivot;
        float depth;
    };
    std::vector<Hit> hits;
    for (size_t i = 0; i < widgets.size(); ++i) {
        const glm::vec3& p = widgets.widgets[i].position;
        const glm::vec3 s = camera.project(p, width, height);
        if (s.z < -1.0f || s.z > 1.0f) continue;  // behind the eye or past the far plane
        const float radius = std::max(widget_radius(bounds, widgets.widgets[i].def) / camera.pixel_size_at(p, height), min_pixels);
        if (glm::length(glm::vec2(s) - pixel) <= radius) hits.push_back({int(i), widgets.widgets[i].def.pivot_only, s.z});
    }
    std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
        return a.pivot != b.pivot ? !a.pivot : a.depth < b.depth;
    });
    std::vector<int> out;
    for (const Hit& h : hits) out.push_back(h.index);
    return out;
}

int pick_widget(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, glm::vec2 pixel, int width,
                int height, float min_pixels) {
    const std::vector<int> under = widgets_under(widgets, bounds, camera, pixel, width, height, min_pixels);
    return under.empty() ? -1 : under.front();
}

int next_under(const std::vector<int>& under, int current) {
    if (under.empty()) return -1;
    const auto it = std::find(under.begin(), under.end(), current);
    return it == under.end() || it + 1 == under.end() ? under.front() : *(it + 1);
}

glm::vec3 drag_position(const Mesh& mesh, const Camera& camera, const glm::vec3& anchor, glm::vec2 pixel, int width,
                        int height, bool snap_to_mesh) {
    const Ray ray = camera.pixel_ray(pixel.x, pixel.y, width, height);
    if (snap_to_mesh)
        if (const auto middle = middle_under_ray(mesh, ray)) return *middle;
    // Plane through the anchor, normal along the view direction: t = n.(anchor - o) / n.d.
    const glm::vec3 n = glm::normalize(camera.target - camera.eye());
    const float denom = glm::dot(n, ray.direction);
    if (std::fabs(denom) < 1e-6f) return anchor;
    return ray.origin + ray.direction * (glm::dot(n, anchor - ray.origin) / denom);
}

}  // namespace rs
