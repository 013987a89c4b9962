// The two bundled sample characters (assets/samples/biped.glb and quadruped.glb), generated as
// smooth unions of capsules and ellipsoids, meshed into one closed genus-0 surface each.
// Their proportions follow the same anatomy tables as the biped and quadruped widget templates,
// so a template's default widgets land inside the body. Deterministic: same mesh every run.
#pragma once
#include "core/mesh/mesh.h"
#include "core/sample/sdf.h"

namespace rs {

// A 1.8 m mannequin in an A-pose (arms 45 degrees down), feet on y = 0, facing +Z.
SdfShape sample_biped_shape();
Mesh make_sample_biped();

// A dog 1.0 m long (snout at +Z, tail at -Z), 0.75 m tall to the ear tips, feet on y = 0.
SdfShape sample_quadruped_shape();
Mesh make_sample_quadruped();

}  // namespace rs
