// Signed distance fields for building smooth organic shapes: a few primitives (negative inside,
// positive outside, distance in metres) joined one after another by a polynomial smooth minimum.
#pragma once
#include "core/mesh/mesh.h"

#include <glm/glm.hpp>

#include <vector>

namespace rs {

float sdf_sphere(glm::vec3 p, glm::vec3 center, float radius);

// An ellipsoid with semi-axes `radii` along the columns of `axes` (orthonormal). The distance is
// Inigo Quilez's first-order approximation: exact on the surface and close to it, which is all
// meshing and blending need.
float sdf_ellipsoid(glm::vec3 p, glm::vec3 center, const glm::mat3& axes, glm::vec3 radii);

// All points within `radius` of the segment a-b.
float sdf_capsule(glm::vec3 p, glm::vec3 a, glm::vec3 b, float radius);

// The convex hull of a sphere of radius ra at a and one of radius rb at b: a tapered limb.
// Needs |ra - rb| < |b - a|; otherwise it is the larger sphere.
float sdf_round_cone(glm::vec3 p, glm::vec3 a, glm::vec3 b, float ra, float rb);

// Polynomial (quadratic) smooth minimum: equals min(a, b) when |a - b| >= k and otherwise dips by
// at most k / 4, which rounds the crease where two shapes meet into a fillet about k wide.
float smooth_min(float a, float b, float k);

// One primitive of a blended shape.
struct SdfPart {
    enum class Kind { Sphere, Ellipsoid, Capsule, RoundCone };
    Kind kind = Kind::Sphere;
    glm::vec3 a{0.0f}, b{0.0f};     // centre, or the two ends of a capsule / round cone
    float ra = 0.0f, rb = 0.0f;     // radius at a and at b
    glm::mat3 axes{1.0f};           // ellipsoid axes (columns)
    glm::vec3 radii{0.0f};          // ellipsoid semi-axes
    float blend = 0.0f;             // smooth-min width joining this part to the ones before it
    // A ball holding the part, and a factor making scale * (|p - center| - radius) a lower bound
    // of distance(p) outside it (1 for exact distances); set by the *_part functions.
    glm::vec3 bound_center{0.0f};
    float bound_radius = 0.0f, bound_scale = 1.0f;

    float distance(glm::vec3 p) const;
    float lower_bound(glm::vec3 p) const { return bound_scale * (glm::length(p - bound_center) - bound_radius); }
    Bounds bounds() const;  // a box holding the part's inside
};

SdfPart sphere_part(glm::vec3 center, float radius, float blend);
SdfPart ellipsoid_part(glm::vec3 center, glm::vec3 radii, float blend, const glm::mat3& axes = glm::mat3(1.0f));
SdfPart capsule_part(glm::vec3 a, glm::vec3 b, float radius, float blend);
SdfPart round_cone_part(glm::vec3 a, glm::vec3 b, float ra, float rb, float blend);

// The same part reflected through the plane x = 0.
SdfPart mirror_x(const SdfPart& part);

// A shape made of parts blended in order. When mirror_symmetric is set the field is evaluated
// at (|x|, y, z), so it is bit-for-bit symmetric about x = 0 whatever order the parts are in.
struct SdfShape {
    std::vector<SdfPart> parts;
    bool mirror_symmetric = false;

    void add(const SdfPart& part) { parts.push_back(part); }
    void add_mirrored_pair(const SdfPart& left);  // `left` (x > 0) and its mirror image
    float operator()(glm::vec3 p) const;
    Bounds bounds() const;  // a box holding the whole inside (blends only add within it)
};

}  // namespace rs
