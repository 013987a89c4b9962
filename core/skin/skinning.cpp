#include "core/skin/skinning.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <vector>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace rs {

void skinning_matrices(std::span<const glm::mat4> world, std::span<const glm::mat4> inverse_bind, std::span<glm::mat4> out) {
    for (size_t j = 0; j < out.size(); ++j) out[j] = world[j] * inverse_bind[j];
}

void skin_linear(const SkinWeights& w, std::span<const glm::mat4> m, std::span<const glm::vec3> positions,
                 std::span<const glm::vec3> normals, std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
    const int k = w.slots;
    const bool with_normals = !normals.empty() && !out_normals.empty();
    for (size_t v = 0; v < positions.size(); ++v) {
        const uint16_t* b = &w.bones[v * k];
        const float* f = &w.weights[v * k];
        // Blend the matrices' columns, then transform once: fewer operations than blending
        // transformed points. SSE (x86-64's baseline) does a column in one instruction.
#if defined(__SSE2__)
        __m128 c[4];
        {
            const float* a = &m[b[0]][0][0];
            const __m128 wf = _mm_set1_ps(f[0]);
            for (int col = 0; col < 4; ++col) c[col] = _mm_mul_ps(wf, _mm_loadu_ps(a + 4 * col));
        }
        for (int i = 1; i < k && f[i] > 0.0f; ++i) {
            const float* a = &m[b[i]][0][0];
            const __m128 wf = _mm_set1_ps(f[i]);
            for (int col = 0; col < 4; ++col) c[col] = _mm_add_ps(c[col], _mm_mul_ps(wf, _mm_loadu_ps(a + 4 * col)));
        }
        const glm::vec3& q = positions[v];
        __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(q.x)), _mm_mul_ps(c[1], _mm_set1_ps(q.y))),
                              _mm_add_ps(_mm_mul_ps(c[2], _mm_set1_ps(q.z)), c[3]));
        alignas(16) float o[4];
        _mm_store_ps(o, r);
        out_positions[v] = glm::vec3(o[0], o[1], o[2]);
        if (with_normals) {
            const glm::vec3& n = normals[v];
            r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(n.x)), _mm_mul_ps(c[1], _mm_set1_ps(n.y))), _mm_mul_ps(c[2], _mm_set1_ps(n.z)));
            _mm_store_ps(o, r);
            const glm::vec3 nn(o[0], o[1], o[2]);
            const float len2 = glm::dot(nn, nn);
            out_normals[v] = len2 > 0.0f ? nn * (1.0f / std::sqrt(len2)) : n;
        }
#else
        glm::mat4 blend = f[0] * m[b[0]];
        for (int i = 1; i < k && f[i] > 0.0f; ++i) blend += f[i] * m[b[i]];
        out_positions[v] = glm::vec3(blend * glm::vec4(positions[v], 1.0f));
        if (with_normals) {
            const glm::vec3 n = glm::mat3(blend) * normals[v];
            const float len = glm::length(n);
            out_normals[v] = len > 0.0f ? n / len : normals[v];
        }
#endif
    }
}

namespace {
// A rigid transform as a unit dual quaternion (real part q0, dual part qe = 0.5 t q0).
struct DualQuat {
    glm::quat real, dual;
};
DualQuat to_dual(const glm::mat4& m) {
    const glm::quat r = glm::normalize(glm::quat_cast(glm::mat3(m)));
    const glm::vec3 t(m[3]);
    return {r, 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * r)};
}
}  // namespace

void skin_dual_quaternion(const SkinWeights& w, std::span<const glm::mat4> m, std::span<const glm::vec3> positions,
                          std::span<const glm::vec3> normals, std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
    const int k = w.slots;
    const bool with_normals = !normals.empty() && !out_normals.empty();
    // One dual quaternion per bone per pose; the buffer is reused (it grows once, never per frame).
    thread_local std::vector<DualQuat> duals;
    duals.resize(m.size());
    for (size_t j = 0; j < m.size(); ++j) duals[j] = to_dual(m[j]);
    for (size_t v = 0; v < positions.size(); ++v) {
        const uint16_t* b = &w.bones[v * k];
        const float* f = &w.weights[v * k];
        const DualQuat& first = duals[b[0]];
        glm::quat real = f[0] * first.real, dual = f[0] * first.dual;
        for (int i = 1; i < k && f[i] > 0.0f; ++i) {
            const DualQuat& d = duals[b[i]];
            const float s = glm::dot(d.real, first.real) < 0.0f ? -f[i] : f[i];  // shortest path
            real += s * d.real;
            dual += s * d.dual;
        }
        const float len = glm::length(real);
        real /= len;
        dual /= len;
        // p' = R p + t, with t = 2 * (dual * conj(real)).xyz
        const glm::quat tq = 2.0f * (dual * glm::conjugate(real));
        out_positions[v] = real * positions[v] + glm::vec3(tq.x, tq.y, tq.z);
        if (with_normals) out_normals[v] = glm::normalize(real * normals[v]);
    }
}

}  // namespace rs
