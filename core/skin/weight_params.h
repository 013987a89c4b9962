// The chosen constants and bone treatments of the automatic weights, in one place. They were
// chosen by leave-one-out over the 14 skinned characters of ../shared/assets (choose on 13,
// score the 14th; tests/core/test_weights_loo.cpp asserts that these defaults are the choice,
// tests/study/weights_study.cpp prints the whole grid), never for one character.
#pragma once

namespace rs {

// Which extra segments a bone heats through (WeightParams::branches).
enum class Branches { Off, Nearest };

struct WeightParams {
    // Baran's c in H = c / d^2: larger is a sharper blend at the joints (the blend length
    // scales as d / sqrt(c)).
    double heat = 4.0;
    // Blender's normal bias, softened (core/skin/bone_distance.h): 0 ranks bones by distance
    // alone, 1 is Blender's.
    float normal_bias = 0.8f;
    // Weights below this fraction of a vertex's total are dropped before renormalising.
    float prune = 0.02f;
    // A re-aimed leaf ends where it comes nearer another deform bone's head than its own (an
    // IK foot hung from the root, a toe): it must not run into the flesh that bone moves.
    bool leaf_stops_at_heads = true;
    // A bone with children that starts outside the mesh and enters it only past this fraction
    // of its length (a root standing on the ground under the body) heats nothing: its children
    // carry the flesh. A bone that never enters (an open sheet's) is left alone.
    bool drop_outside_parents = true;
    float outside_entry = 0.25f;
    // A bone's flesh lies between its head and its children's heads, not only along the one
    // segment to its tail. Importers aim a bone with several children at one of them
    // (Blender's glTF importer aims a head with two ears at one ear, a pelvis at one thigh),
    // leaving the other side to the children. Branches (core/skin/bone_distance.h:
    // source_segments) add segments from a bone's head to its other children's heads. (A
    // narrower rule, only the mirror twin of the aimed child, fitted the 11 Quaternius files
    // better and the others worse; it is gone: see the README's weights section.)
    Branches branches = Branches::Nearest;
    // A separate piece of the mesh that gives at least this share of its weight to one bone
    // moves wholly with that bone (core/skin/rigid_pieces.h: eyes, teeth, a robot's plates); 0
    // blends every piece.
    float rigid_share = 0.8f;
    // On a mirror-symmetric mesh with mirror-symmetric bones (plane x = 0), the weights are
    // averaged with their mirror image, so they are symmetric by construction.
    bool symmetrize = true;
};

// On RigStudio's own skeleton (Build Rig, core/skin/rig_binding.h) there are no artist weights
// to score against, so its constants are chosen on the posed-deformation test instead
// (tests/core/test_posed_deformation.cpp: 16 characters, eight poses; the most poses within
// their bound, then the fewest bad triangles, over heat 2 to 5, bias 0.55 to 1 and branches on
// or off; leave-one-out in the README's weights section). Its blend is wider and its normal
// bias Blender's own: RigStudio's bones are aimed as its rig needs, and what counts there is
// how the skin bends, not how close it comes to an artist's painting on another skeleton.
inline WeightParams rig_weight_params() {
    WeightParams p;
    p.heat = 2.5;
    p.normal_bias = 1.0f;
    return p;
}

}  // namespace rs
