// A similarity mapping segment (p0, p1) onto (a, b): x -> a + s R (x - p0), with s the length
// ratio and R the smallest rotation turning (p1 - p0) into (b - a) (Rodrigues' formula about
// their cross product).
#include "core/fit/fit_tools.h"

#include <algorithm>
#include <cmath>

namespace rs {

glm::vec3 FitTarget::at(const std::string& name) const {
    const int i = set.find(name);
    return i >= 0 ? set.widgets[i].position : glm::vec3(0.0f);
}

glm::vec3 FitTarget::template_at(const std::string& name) const {
    const int i = placed.find(name);
    return i >= 0 ? placed.widgets[i].position : at(name);
}

bool FitTarget::is_locked(const std::string& name) const {
    return locked && std::find(locked->begin(), locked->end(), name) != locked->end();
}

void FitTarget::put(const std::string& name, glm::vec3 p, float confidence) {
    const int i = set.find(name);
    if (i < 0 || is_locked(name)) return;
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return;
    Widget& w = set.widgets[i];
    if (w.def.side == Side::Center) p.x = 0.0f;
    w.position = p;
    report.confidence[name] = confidence;
    const int m = set.mirror_of(i);
    if (m >= 0 && !is_locked(set.widgets[m].def.name)) {
        set.widgets[m].position = mirror_point(p);
        report.confidence[set.widgets[m].def.name] = confidence;
    }
}

float polyline_length(const std::vector<glm::vec3>& points) {
    float len = 0.0f;
    for (size_t i = 1; i < points.size(); ++i) len += glm::length(points[i] - points[i - 1]);
    return len;
}

glm::vec3 along_polyline(const std::vector<glm::vec3>& points, float fraction) {
    if (points.empty()) return glm::vec3(0.0f);
    const float total = polyline_length(points);
    if (!(total > 0.0f)) return points.front();
    float want = std::clamp(fraction, 0.0f, 1.0f) * total;
    for (size_t i = 1; i < points.size(); ++i) {
        const float seg = glm::length(points[i] - points[i - 1]);
        if (want <= seg && seg > 0.0f) return glm::mix(points[i - 1], points[i], want / seg);
        want -= seg;
    }
    return points.back();
}

std::vector<glm::vec3> symmetric_polyline(const std::vector<glm::vec3>& left, const std::vector<glm::vec3>& right) {
    std::vector<glm::vec3> line;
    const size_t n = std::min(left.size(), right.size());
    for (size_t i = 0; i < n; ++i) {
        const float f = n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.0f;
        line.push_back(0.5f * (along_polyline(left, f) + mirror_point(along_polyline(right, f))));
    }
    return line;
}

std::vector<float> chain_fractions(const FitTarget& t, const std::vector<std::string>& chain) {
    std::vector<glm::vec3> pts;
    for (const std::string& n : chain) pts.push_back(t.template_at(n));
    const float total = polyline_length(pts);
    std::vector<float> f(chain.size(), 0.0f);
    float run = 0.0f;
    for (size_t i = 1; i < pts.size(); ++i) {
        run += glm::length(pts[i] - pts[i - 1]);
        f[i] = total > 0.0f ? run / total : static_cast<float>(i) / static_cast<float>(pts.size() - 1);
    }
    return f;
}

void put_chain(FitTarget& t, const std::vector<std::string>& chain, const std::vector<glm::vec3>& points, float confidence) {
    const std::vector<float> f = chain_fractions(t, chain);
    for (size_t i = 0; i < chain.size(); ++i) t.put(chain[i], along_polyline(points, f[i]), confidence);
}

namespace {

glm::vec3 rotate(const glm::vec3& x, const glm::vec3& u, const glm::vec3& v) {
    // R u = v for unit u, v: R x = x c + (k x x) + k (k . x) (1 - c) / s^2 with k = u x v.
    const glm::vec3 k = glm::cross(u, v);
    const float c = glm::dot(u, v), s2 = glm::dot(k, k);
    if (s2 < 1e-12f) return c > 0.0f ? x : -x;
    return x * c + glm::cross(k, x) + k * (glm::dot(k, x) * (1.0f - c) / s2);
}

}  // namespace

glm::vec3 map_similar(const glm::vec3& x, const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& a, const glm::vec3& b) {
    const float l0 = glm::length(p1 - p0), l1 = glm::length(b - a);
    if (!(l0 > 0.0f) || !(l1 > 0.0f)) return x - p0 + a;
    return a + (l1 / l0) * rotate(x - p0, (p1 - p0) / l0, (b - a) / l1);
}

namespace {

// The part of p - a perpendicular to the line through a and b.
glm::vec3 offset_from_line(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = b - a;
    const float len2 = glm::dot(d, d);
    const glm::vec3 v = p - a;
    return len2 > 0.0f ? v - d * (glm::dot(v, d) / len2) : v;
}

}  // namespace

bool keep_bend(FitTarget& t, const std::string& root, const std::string& mid, const std::string& end, float min_fraction) {
    if (!t.has(root) || !t.has(mid) || !t.has(end) || t.is_locked(mid)) return false;
    const glm::vec3 a = t.at(root), b = t.at(mid), c = t.at(end);
    const glm::vec3 want = offset_from_line(t.template_at(mid), t.template_at(root), t.template_at(end));
    const glm::vec3 have = offset_from_line(b, a, c);
    const float want_len = glm::length(want);
    if (!(want_len > 0.0f) || (glm::dot(have, want) > 0.0f && glm::length(have) >= min_fraction * glm::length(c - a))) return false;
    const float len = std::max(glm::length(have), min_fraction * glm::length(c - a));
    const auto conf = t.report.confidence.find(mid);
    t.put(mid, b - have + want * (len / want_len), conf != t.report.confidence.end() ? conf->second * kConfidenceOutside : kConfidenceDerived);
    return true;
}

void carry_subtree(FitTarget& t, const std::string& root, const std::string& from, const std::string& to,
                   const glm::vec3& a, const glm::vec3& b, float confidence) {
    const glm::vec3 p0 = t.template_at(from), p1 = t.template_at(to);
    const int r = t.set.find(root);
    if (r < 0) return;
    std::vector<bool> under(t.set.size(), false);
    under[r] = true;
    for (size_t i = r + 1; i < t.set.size(); ++i) {
        const int p = t.set.find(t.set.widgets[i].def.parent);
        if (p < 0 || !under[p]) continue;
        under[i] = true;
        const std::string& name = t.set.widgets[i].def.name;
        if (t.set.widgets[i].def.side == Side::Right) continue;  // set through its left partner
        t.put(name, map_similar(t.template_at(name), p0, p1, a, b), confidence);
    }
}

}  // namespace rs
