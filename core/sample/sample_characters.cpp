#include "core/sample/sample_characters.h"

#include "core/sample/marching_tetrahedra.h"

#include <cmath>

namespace rs {
namespace {

// Biped anatomy is given in fractions of the height; everything is scaled by it.
constexpr float kBipedHeight = 1.8f;
// Quadruped anatomy: x in body widths, y in heights, z in lengths; radii are in metres.
constexpr float kDogWidth = 0.30f, kDogHeight = 0.75f, kDogLength = 1.0f;

// Grid cells: about two cells across the thinnest part (hand, thumb, ears, tail tip) keeps every
// part whole, and gives about 19 thousand vertices each. Both shapes stay one genus-0 surface
// for any cell from 0.017 to 0.026 (biped) and 0.012 to 0.018 (dog), so these sit well inside.
constexpr float kBipedCell = 0.022f;
constexpr float kDogCell = 0.016f;
constexpr int kRelaxIterations = 6;

glm::vec3 biped(float x, float y, float z) { return glm::vec3(x, y, z) * kBipedHeight; }
float biped_r(float r) { return r * kBipedHeight; }
glm::vec3 dog(float x, float y, float z) { return {x * kDogWidth, y * kDogHeight, z * kDogLength}; }

void add_biped_torso_and_head(SdfShape& s) {
    s.add(ellipsoid_part(biped(0, 0.53f, 0), biped(0.095f, 0.065f, 0.075f), 0));             // pelvis
    s.add(ellipsoid_part(biped(0, 0.625f, 0.005f), biped(0.08f, 0.07f, 0.068f), biped_r(0.05f)));  // belly
    s.add(ellipsoid_part(biped(0, 0.73f, 0), biped(0.095f, 0.085f, 0.085f), biped_r(0.05f)));  // chest
    s.add(capsule_part(biped(0, 0.79f, 0), biped(0, 0.875f, 0.005f), biped_r(0.03f), biped_r(0.03f)));  // neck
    // Head centre (0, 0.92, 0.01), crown at y = 1.0 exactly; jaw towards the chin at z 0.05+.
    s.add(ellipsoid_part(biped(0, 0.92f, 0.01f), biped(0.058f, 0.08f, 0.068f), biped_r(0.03f)));
    s.add(ellipsoid_part(biped(0, 0.878f, 0.035f), biped(0.042f, 0.035f, 0.038f), biped_r(0.03f)));
    s.add(ellipsoid_part(biped(0, 0.915f, 0.075f), biped(0.012f, 0.018f, 0.015f), biped_r(0.012f)));  // nose
}

// The left arm (+X) in the A-pose: from the shoulder along (cos 45, -sin 45, 0).
void add_biped_left_arm(SdfShape& s) {
    const glm::vec3 dir(std::sqrt(0.5f), -std::sqrt(0.5f), 0.0f);
    const glm::vec3 shoulder = biped(0.10f, 0.81f, 0);
    const glm::vec3 elbow = shoulder + biped_r(0.17f) * dir;
    const glm::vec3 wrist = shoulder + biped_r(0.32f) * dir;
    s.add_mirrored_pair(capsule_part(biped(0.02f, 0.81f, 0.02f), shoulder, biped_r(0.03f), biped_r(0.03f)));  // clavicle
    s.add_mirrored_pair(sphere_part(shoulder, biped_r(0.038f), biped_r(0.03f)));
    s.add_mirrored_pair(round_cone_part(shoulder, elbow, biped_r(0.034f), biped_r(0.027f), biped_r(0.02f)));
    s.add_mirrored_pair(round_cone_part(elbow, wrist, biped_r(0.027f), biped_r(0.02f), biped_r(0.015f)));
    // Mitten hand, 0.10 H from wrist to fingertip, flat across the palm normal (down and in);
    // the thumb lobe points forward (+Z) from the base of the palm, spread wide: a thumb lying
    // along the hand leaves a gap under two cells, which the grid can close into a handle.
    const glm::vec3 width(0, 0, 1), palm = glm::cross(dir, width);
    const glm::mat3 hand_axes(dir, width, palm);
    s.add_mirrored_pair(ellipsoid_part(wrist + biped_r(0.05f) * dir, biped(0.052f, 0.027f, 0.014f), biped_r(0.015f), hand_axes));
    const glm::vec3 thumb_base = wrist + biped_r(0.02f) * dir + biped_r(0.012f) * width + biped_r(0.004f) * palm;
    const glm::vec3 thumb_tip = wrist + biped_r(0.04f) * dir + biped_r(0.05f) * width + biped_r(0.012f) * palm;
    s.add_mirrored_pair(capsule_part(thumb_base, thumb_tip, biped_r(0.012f), biped_r(0.01f)));
}

void add_biped_left_leg(SdfShape& s) {
    const glm::vec3 hip = biped(0.055f, 0.50f, 0), knee = biped(0.06f, 0.28f, 0.01f), ankle = biped(0.065f, 0.045f, -0.015f);
    // The blend between the legs stays small so the thighs do not web together below the crotch.
    s.add_mirrored_pair(round_cone_part(hip, knee, biped_r(0.045f), biped_r(0.032f), biped_r(0.02f)));
    s.add_mirrored_pair(round_cone_part(knee, ankle, biped_r(0.032f), biped_r(0.02f), biped_r(0.015f)));
    s.add_mirrored_pair(ellipsoid_part(biped(0.06f, 0.20f, -0.012f), biped(0.03f, 0.06f, 0.032f), biped_r(0.02f)));  // calf
    s.add_mirrored_pair(sphere_part(ankle, biped_r(0.022f), biped_r(0.015f)));
    // Foot: heel (back at z -0.045) to ball, then the toes to z 0.12; soles touch y = 0.
    s.add_mirrored_pair(round_cone_part(biped(0.065f, 0.025f, -0.02f), biped(0.07f, 0.02f, 0.075f), biped_r(0.025f),
                                        biped_r(0.02f), biped_r(0.02f)));
    s.add_mirrored_pair(capsule_part(biped(0.07f, 0.016f, 0.075f), biped(0.07f, 0.016f, 0.104f), biped_r(0.016f), biped_r(0.01f)));
}

void add_dog_body_and_head(SdfShape& s) {
    s.add(sphere_part(dog(0, 0.62f, -0.27f), 0.11f, 0));                                  // rump
    s.add(round_cone_part(dog(0, 0.62f, -0.28f), dog(0, 0.64f, 0.18f), 0.10f, 0.115f, 0.06f));  // spine
    s.add(ellipsoid_part(dog(0, 0.60f, 0.20f), glm::vec3(0.135f, 0.135f, 0.13f), 0.06f));  // chest
    s.add(round_cone_part(dog(0, 0.68f, 0.28f), dog(0, 0.85f, 0.38f), 0.075f, 0.06f, 0.04f));  // neck
    s.add(ellipsoid_part(dog(0, 0.85f, 0.38f), glm::vec3(0.075f, 0.075f, 0.085f), 0.03f));  // head
    // Snout to the nose tip at z = 0.50.
    s.add(round_cone_part(dog(0, 0.833f, 0.40f), dog(0, 0.813f, 0.475f), 0.05f, 0.028f, 0.03f));
    s.add(sphere_part(dog(0, 0.82f, 0.482f), 0.018f, 0.01f));
    // Ears: lobes above the head at x = +-0.2 W, tips at y = 1.0 H.
    s.add_mirrored_pair(ellipsoid_part(dog(0.2f, 0.94f, 0.36f), glm::vec3(0.022f, 0.045f, 0.019f), 0.02f));
    // Tail from the croup curving up to (0, 0.78 H, -0.50 L), tapering but never thinner than
    // about 1.5 grid cells.
    const glm::vec3 tail[4] = {dog(0, 0.65f, -0.33f), dog(0, 0.68f, -0.40f), dog(0, 0.727f, -0.46f), dog(0, 0.78f, -0.50f)};
    const float tail_r[4] = {0.032f, 0.028f, 0.025f, 0.022f};
    for (int i = 0; i < 3; ++i) s.add(round_cone_part(tail[i], tail[i + 1], tail_r[i], tail_r[i + 1], 0.02f));
}

// A limb through `joints` (left side), tapering through `radii`, joined with small blends.
void add_left_limb(SdfShape& s, const std::vector<glm::vec3>& joints, const std::vector<float>& radii, float blend) {
    for (size_t i = 0; i + 1 < joints.size(); ++i)
        s.add_mirrored_pair(round_cone_part(joints[i], joints[i + 1], radii[i], radii[i + 1], blend));
}

void add_dog_left_legs(SdfShape& s) {
    // Front: scapula, shoulder, elbow, carpus, paw.
    add_left_limb(s, {dog(0.20f, 0.70f, 0.22f), dog(0.28f, 0.52f, 0.24f), dog(0.30f, 0.35f, 0.20f), dog(0.30f, 0.12f, 0.22f),
                      dog(0.30f, 0.045f, 0.25f)},
                  {0.06f, 0.05f, 0.037f, 0.03f, 0.028f}, 0.02f);
    s.add_mirrored_pair(ellipsoid_part(dog(0.30f, 0.033f, 0.255f), glm::vec3(0.034f, 0.025f, 0.036f), 0.02f));  // to toe tip z 0.29
    // Hind: hip, stifle, hock, paw.
    add_left_limb(s, {dog(0.28f, 0.60f, -0.28f), dog(0.30f, 0.38f, -0.20f), dog(0.30f, 0.16f, -0.32f), dog(0.30f, 0.045f, -0.30f)},
                  {0.065f, 0.042f, 0.028f, 0.027f}, 0.02f);
    s.add_mirrored_pair(ellipsoid_part(dog(0.30f, 0.033f, -0.295f), glm::vec3(0.034f, 0.025f, 0.036f), 0.02f));  // toe tip z -0.26
}

Mesh mesh_character(const SdfShape& shape, float cell, const std::string& name, glm::vec4 color) {
    MeshSdfOptions options;
    options.relax_iterations = kRelaxIterations;
    options.mirror_x = true;
    Mesh mesh = mesh_sdf([&shape](glm::vec3 p) { return shape(p); }, shape.bounds(), cell, options);
    mesh.source = "sample:" + name;
    mesh.materials.push_back({name, color, -1});
    for (Primitive& prim : mesh.primitives) prim.material = 0;
    return mesh;
}

}  // namespace

SdfShape sample_biped_shape() {
    SdfShape s;
    s.mirror_symmetric = true;
    add_biped_torso_and_head(s);
    add_biped_left_arm(s);
    add_biped_left_leg(s);
    return s;
}

SdfShape sample_quadruped_shape() {
    SdfShape s;
    s.mirror_symmetric = true;
    add_dog_body_and_head(s);
    add_dog_left_legs(s);
    return s;
}

Mesh make_sample_biped() {
    return mesh_character(sample_biped_shape(), kBipedCell, "mannequin", {0.80f, 0.77f, 0.74f, 1.0f});
}

Mesh make_sample_quadruped() {
    return mesh_character(sample_quadruped_shape(), kDogCell, "dog", {0.62f, 0.42f, 0.26f, 1.0f});
}

}  // namespace rs
