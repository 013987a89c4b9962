// The 14 skinned characters of ../shared/assets with Blender 3.4.1's bone heat figure on the
// same bones (mean L1 to the artist's weights, exact, from ../shared/assets/README.md), and the
// score of RigStudio's weights on them for a set of WeightParams.
#pragma once
#include "core/io/gltf_load.h"
#include "core/skin/skin_weights.h"

#include <string>
#include <vector>

namespace rs::test {

struct WeightReference {
    const char* name;   // NAME.glb, NAME.skel.json, NAME.artist.json in ../shared/assets
    double blender_l1;  // Blender's bone heat on NAME.skel.json (registered_skeleton)
};
const std::vector<WeightReference>& weight_references();

// A loaded character: mesh, artist bones, artist weights by name.
struct WeightCase {
    std::string name;
    double blender_l1 = 0.0;
    Mesh mesh;
    std::vector<Bone> bones;
    std::vector<std::vector<std::pair<std::string, float>>> artist;
};
std::vector<WeightCase> load_weight_cases();  // empty when ../shared is absent

// NAME.skel.json from ../shared/assets, on its mesh: when all its heads lie one same offset away
// from where NAME.glb's own skin puts them in its bind pose (the mesh node's transform left out
// when the file was made: ShibaInu's lies 0.062 behind), the bones are moved onto the skin's.
// `moved` gets the offset applied (zero when none was needed).
std::vector<Bone> registered_skeleton(const std::string& name, glm::vec3* moved = nullptr);

// Any skinned glTF file as a case, for characters nobody here tuned on: its mesh, its skin's
// joints as bones and the file's own weights as the artist's (blender_l1 left 0).
// weight_case_bones says how the bones are made.
WeightCase weight_case_from_gltf(const std::string& path);

// Bones from a glTF skin in its bind pose: each head where the skin puts the joint (mesh_world
// times its inverse bind matrix). A bone with one child ends at that child's head; with several,
// at the one nearest its joint's Y axis (the axis Blender and Mixamo run a bone along) if one
// is within 26 degrees of it (cosine 0.9), else at the one most nearly straight on from its
// parent; a leaf repeats its parent's bone. A joint that no vertex weights does not deform
// (read_gltf_skin reads every skin over the first skin's joints, and rigid parts under joints).
std::vector<Bone> weight_case_bones(const GltfSkin& skin);

// Mean L1 to the artist of compute_skin_weights with `params` (4 influences).
double weight_score(const WeightCase& c, const WeightParams& params, WeightReport* report = nullptr);

// The settings leave-one-out chooses among: every combination of the heat constant, the
// normal bias, the prune threshold, the two bone treatments and the branches on or off, and
// the rigid share (the rest at their defaults).
std::vector<WeightParams> weight_grid();
// Sets one constant from "key=value" (keys: heat bias prune stop drop entry sym branch=0|1
// rigid); false when kv is no such pair.
bool set_weight_param(WeightParams& p, const std::string& kv);
std::string describe(const WeightParams& p);

// scores[s][c]: the score of grid[s] on cases[c]. Settings that differ only in their rigid
// share (innermost in weight_grid) share one solve: make_pieces_rigid is the weights' last step.
std::vector<std::vector<double>> grid_scores(const std::vector<WeightParams>& grid, const std::vector<WeightCase>& cases);

// scores[s][c]: the score of setting s on case c. The setting chosen on all cases (most cases
// below Blender's figure, then least mean of score / Blender's figure), and per case the score
// it gets when the setting is chosen on the other cases only (leave-one-out).
struct LeaveOneOut {
    size_t all_in = 0;                // the setting chosen on every case
    std::vector<size_t> chosen;       // per case, the setting chosen without it
    std::vector<double> held_out;     // per case, its score under that setting
};
LeaveOneOut leave_one_out(const std::vector<std::vector<double>>& scores, const std::vector<WeightCase>& cases);

}  // namespace rs::test
