// The weights on RigStudio's own skeleton (the main path: open, fit, Build Rig, bind), posed.
// Every shared character's rig takes a fixed set of poses, found from the rig's structure, not
// from names: arms raised 60 degrees (FK, the shoulder turned about whichever of its axes
// lifts the wrist most), arms swung 60 degrees forward (towards the elbow's fold), knees bent
// (the leg IK controls lifted and moved forward), the head turned 45 degrees (about up) and
// tilted 30 (about the front), the tail curled (each tail control 25 degrees about the
// character's left), the chest bent 30 degrees forward and twisted 30 about the spine. On the
// skinned mesh (linear blend skinning, as the viewport draws it) no region may collapse or
// tear: a triangle is bad when its area grows or shrinks by more than 10x, or when it flips
// (its normal turns against its rest normal carried by its first vertex's heaviest joint). The bound is the artist's own weights (NAME.artist.json) on the
// same joint motions: each artist bone moves with the RigStudio joint nearest its head. A
// character without artist weights is held to Blender 3.4's automatic weights (bone heat) on
// RigStudio's own bones, which the test computes with Blender (tools/blender/bone_heat.py), and
// Blender's figures are printed for every character. And no limb joint twists about its own
// bone by 60 degrees or more. tests/study/posed_grid.py runs it over a grid of constants
// (RS_WEIGHTS) and prints the choice and its leave-one-out.
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/module_registry.h"
#include "core/rig/rotation.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/prune_weights.h"
#include "core/skin/skinning.h"
#include "core/skin/weights_files.h"
#include "support/blender_heat.h"
#include "support/test_support.h"
#include "support/weight_references.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

using namespace rs;
using rs::test::BlenderWeights;
using rs::test::blender_bone_heat;

namespace {

// The rig's weight constants (rig_weight_params), or for a study run of the choice behind
// them, those RS_WEIGHTS names ("heat=3 bias=0.8 branch=0": the keys of set_weight_param).
WeightParams posed_params() {
    WeightParams p = rig_weight_params();
    std::istringstream in(std::getenv("RS_WEIGHTS") ? std::getenv("RS_WEIGHTS") : "");
    for (std::string kv; in >> kv;)
        if (!test::set_weight_param(p, kv)) ADD_FAILURE() << "RS_WEIGHTS: no such constant: " << kv;
    return p;
}

// The most a limb joint may turn about its own bone in these poses, in degrees.
constexpr float kMostTwist = 60.0f;

struct TestPose {
    const char* name;
    RigPose pose;
};

// Raises an arm 60 degrees by its FK shoulder control: of the turns about the control's Y and
// Z axes, either way, the one that lifts the wrist highest (Y or Z swings the arm off its
// bone, whichever way the rig's frames put them; X would only twist it).
void raise_arm(const Rig& rig, const RigModule& m, RigPose& pose, RigState& scratch) {
    glm::vec3& rotate = pose.channels[size_t(m.limb.fk_controls[0])].rotate;
    const glm::vec3 turns[] = {{0, 60, 0}, {0, -60, 0}, {0, 0, 60}, {0, 0, -60}};
    glm::vec3 best = turns[0];
    float highest = -1e30f;
    for (const glm::vec3& t : turns) {
        rotate = t;
        evaluate(rig, pose, scratch);
        const float wrist = scratch.world[rig.deform_nodes[size_t(m.limb.joints[2])]][3].y;
        if (wrist > highest) highest = wrist, best = t;
    }
    rotate = best;
}

// Turns a control by `degrees` about whichever of its own axes lies nearest a world direction
// at rest (a control's X runs along its bone, so which axis is "up" differs between a biped's
// head and a quadruped's), signed so that the turn is about that direction.
void turn_about(const Rig& rig, const RigState& rest, RigPose& pose, size_t control, glm::vec3 world, float degrees) {
    const glm::mat3 frame(rest.world[size_t(rig.controls[control].node)]);
    int nearest = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(glm::dot(glm::normalize(frame[k]), world)) > std::fabs(glm::dot(glm::normalize(frame[nearest]), world))) nearest = k;
    pose.channels[control].rotate[nearest] = glm::dot(frame[nearest], world) < 0.0f ? -degrees : degrees;
}

std::vector<TestPose> fixed_poses(const Rig& rig) {
    RigState scratch, rest;
    scratch.resize(rig);
    rest.resize(rig);
    evaluate(rig, rest_pose(rig), rest);
    std::vector<TestPose> out;
    out.reserve(8);  // the references below stay valid
    auto pose = [&](const char* name) -> RigPose& { return out.emplace_back(TestPose{name, rest_pose(rig)}).pose; };
    RigPose& arms = pose("arms up");
    RigPose& forward = pose("arms forward");
    RigPose& knees = pose("knees bent");
    RigPose& turned = pose("head turned");
    RigPose& tilted = pose("head tilted");
    RigPose& tail = pose("tail curled");
    RigPose& bent = pose("chest bent");
    RigPose& twisted = pose("chest twisted");
    // The characters face +Z with +Y up (OpenOptions::axes); +X is their left.
    const glm::vec3 up(0, 1, 0), front(0, 0, 1), left(1, 0, 0);
    for (const RigModule& m : rig.modules) {
        const LimbRoles& l = m.limb;
        // Arms start in FK, legs in IK (the rig's defaults).
        if (m.type == "arm" && l.fk_controls[0] >= 0) {
            raise_arm(rig, m, arms, scratch);
            forward.channels[size_t(l.fk_controls[0])].rotate.z = 60.0f;  // Z turns X towards Y, the fold
        }
        if ((m.type == "leg" || m.type == "hindLeg" || m.type == "frontLeg") && l.ik_control >= 0) {
            knees.channels[size_t(l.ik_control)].translate = glm::vec3(0.0f, 0.15f, 0.1f) * rig.height;
        }
        if (m.type == "tail")
            for (int c : m.controls)
                if (rig.controls[size_t(c)].kind == "fk") turn_about(rig, rest, tail, size_t(c), left, 25.0f);
    }
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        if (rig.controls[c].kind == "head") {
            turn_about(rig, rest, turned, c, up, 45.0f);
            turn_about(rig, rest, tilted, c, front, 30.0f);
        }
        if (rig.controls[c].kind == "chest") {
            turn_about(rig, rest, bent, c, left, 30.0f);        // forward: about +X, up turns to the front
            twisted.channels[c].rotate.x = 30.0f;              // about the spine (the control's X)
        }
    }
    return out;
}

struct Damage {
    size_t collapsed = 0, torn = 0, flipped = 0, triangles = 0;
    size_t bad() const { return collapsed + torn + flipped; }
};

Damage measure(const Mesh& mesh, const SkinWeights& w, const std::vector<glm::mat4>& skin, const std::vector<glm::vec3>& posed) {
    Damage d;
    const float diagonal = glm::length(compute_bounds(mesh).size());
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        const uint32_t a = mesh.indices[f], b = mesh.indices[f + 1], c = mesh.indices[f + 2];
        const glm::vec3 n0 = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        const glm::vec3 n1 = glm::cross(posed[b] - posed[a], posed[c] - posed[a]);
        const float a0 = glm::length(n0), a1 = glm::length(n1);
        if (a0 < 1e-8f * diagonal * diagonal) continue;  // degenerate at rest already
        ++d.triangles;
        d.collapsed += a1 < 0.1f * a0;
        d.torn += a1 > 10.0f * a0;
        const glm::mat3 r(skin[w.bones[size_t(a) * size_t(w.slots)]]);  // the heaviest joint's rotation
        d.flipped += a1 >= 0.1f * a0 && glm::dot(n1, r * n0) < 0.0f;
    }
    return d;
}

// The artist's weights (NAME.artist.json) on the same pose: each artist bone moves with the
// RigStudio joint nearest its head, so both skins take the same joint motions. Empty when
// the character has no artist weights.
struct ArtistSkin {
    SkinWeights weights;
    std::vector<int> joint_of_bone;  // artist bone -> RigStudio skeleton joint
};
std::optional<ArtistSkin> artist_skin(const std::string& name, const Mesh& mesh, const Rig& rig) {
    const std::string stem = name.substr(0, name.rfind('.'));
    const std::string weights = test::shared_asset(stem + ".artist.json"), skel = test::shared_asset(stem + ".skel.json");
    if (weights.empty() || !std::filesystem::exists(weights) || !std::filesystem::exists(skel)) return std::nullopt;
    const std::vector<Bone> bones = test::registered_skeleton(stem);
    const auto dense = load_weights_by_name(weights);
    if (dense.size() != mesh.vertex_count()) return std::nullopt;
    ArtistSkin a;
    std::map<std::string, int> index;
    for (size_t b = 0; b < bones.size(); ++b) {
        index[bones[b].name] = int(b);
        int best = 0;
        float best_d = 1e30f;
        for (size_t j = 0; j < rig.skeleton.joints.size(); ++j) {
            const float d = glm::length(glm::vec3(rig.skeleton.joints[j].rest[3]) - bones[b].head);
            if (rig.skeleton.joints[j].deform && d < best_d) best_d = d, best = int(j);
        }
        a.joint_of_bone.push_back(best);
    }
    a.weights.slots = 8;
    a.weights.bones.assign(mesh.vertex_count() * 8, 0);
    a.weights.weights.assign(mesh.vertex_count() * 8, 0.0f);
    for (size_t v = 0; v < dense.size(); ++v) {
        std::vector<std::pair<int, float>> list;
        for (const auto& [bone, w] : dense[v]) list.emplace_back(index.at(bone), w);
        prune_and_normalize(list, 8, &a.weights.bones[v * 8], &a.weights.weights[v * 8], 0.0f);
    }
    return a;
}

// The limb joint that turns most about its own bone, relative to its parent (a raised arm
// carries its fingers round without twisting them), and by how many degrees. A flip of the IK's
// fold side twisted lifted thighs by 180 degrees, which the flip count cannot see (it compares
// each triangle with its heaviest joint's own turn). A limb whose end rises above its root is
// left out: the rotate-plane solve then truly folds it through the pole's plane the other way
// (a short-legged character's foot lifted above its hip bends the knee backwards).
std::pair<std::string, float> most_twisted_limb_joint(const Rig& rig, const RigState& state, const std::vector<glm::mat4>& skin) {
    const auto above_its_root = [&](const std::string& module) {
        for (const RigModule& m : rig.modules)
            if (m.name == module && m.has_ik())
                return state.world[rig.deform_nodes[size_t(m.limb.joints[2])]][3].y >
                       state.world[rig.deform_nodes[size_t(m.limb.joints[0])]][3].y;
        return false;
    };
    std::pair<std::string, float> most{"", 0.0f};
    for (size_t j = 0; j < rig.skeleton.joints.size(); ++j) {
        const Joint& joint = rig.skeleton.joints[j];
        if (!joint.deform || !find_module_type(joint.type).traits.limb_like || above_its_root(joint.module)) continue;
        glm::mat3 turn(skin[j]);
        if (joint.parent >= 0) turn = glm::transpose(glm::mat3(skin[size_t(joint.parent)])) * turn;
        const float t = std::fabs(swing_twist(glm::quat_cast(turn), glm::vec3(joint.rest[0])).twist_deg);
        if (t > most.second) most = {joint.name, t};
    }
    return most;
}

}  // namespace

TEST(PosedDeformation, NoCharactersSkinCollapsesTearsOrFlips) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    // Every character opened and rigged first, for one Blender run over all of them.
    struct Rigged {
        Scene scene;
        Rig rig;
    };
    std::vector<Rigged> rigged;
    std::vector<test::BlenderInput> inputs;
    rigged.reserve(characters.size());  // the meshes' addresses stay valid
    for (const test::SharedCharacter& ch : characters) {
        Rigged& r = rigged.emplace_back(Rigged{test::open_character(ch), {}});
        r.rig = build_scene_rig(r.scene).result.rig;
        inputs.push_back({&r.scene.mesh, skeleton_bones(r.rig.skeleton)});
    }
    // Blender's automatic weights on the same bones.
    BlenderWeights blender_all = blender_bone_heat(inputs);
    ASSERT_EQ(blender_all.problem, "");
    for (size_t i = 0; i < characters.size(); ++i) {
        const test::SharedCharacter& ch = characters[i];
        SCOPED_TRACE(ch.name);
        const Scene& scene = rigged[i].scene;
        const Rig& rig = rigged[i].rig;
        const SkinWeights w = bind_skin(scene.mesh, rig.skeleton, {}, nullptr, posed_params());
        RigState state;
        state.resize(rig);
        std::vector<glm::vec3> posed(scene.mesh.vertex_count());
        const std::optional<ArtistSkin> artist = artist_skin(ch.name, scene.mesh, rig);
        // The twist joints get their share of Blender's weights as of ours.
        SkinWeights& blender = blender_all.weights[i];
        share_twist_weights(rig.skeleton, scene.mesh.positions, blender);
        const RigPose rest = rest_pose(rig);
        for (const TestPose& p : fixed_poses(rig)) {
            bool posed_any = false;
            for (size_t c = 0; c < rig.controls.size(); ++c)
                posed_any = posed_any || p.pose.channels[c].rotate != rest.channels[c].rotate ||
                            p.pose.channels[c].translate != rest.channels[c].translate;
            if (!posed_any) continue;  // a biped has no tail
            evaluate(rig, p.pose, state);
            const std::vector<glm::mat4> skin = rig_skinning_matrices(rig, state);
            skin_linear(w, skin, scene.mesh.positions, {}, posed, {});
            const Damage d = measure(scene.mesh, w, skin, posed);
            float moved = 0.0f;
            for (size_t v = 0; v < posed.size(); ++v) moved = std::max(moved, glm::length(posed[v] - scene.mesh.positions[v]));
            std::cout << ch.name << ", " << p.name << " (moves the skin up to " << moved / rig.height << " of the height): ours "
                      << d.collapsed << " collapsed, " << d.torn << " torn, " << d.flipped << " flipped of " << d.triangles;
            // The bound: the artist's own weights on the same joint motions, or where the
            // character has none, Blender's bone heat on RigStudio's skeleton; plus 0.2% of the
            // triangles and 2.
            skin_linear(blender, skin, scene.mesh.positions, {}, posed, {});
            const Damage b = measure(scene.mesh, blender, skin, posed);
            std::cout << "; Blender's " << b.collapsed << ", " << b.torn << ", " << b.flipped;
            double reference = double(b.bad());
            if (artist) {
                std::vector<glm::mat4> moves;
                for (int j : artist->joint_of_bone) moves.push_back(skin[size_t(j)]);
                skin_linear(artist->weights, moves, scene.mesh.positions, {}, posed, {});
                const Damage a = measure(scene.mesh, artist->weights, moves, posed);
                std::cout << "; the artist's " << a.collapsed << ", " << a.torn << ", " << a.flipped;
                reference = double(a.bad());
            }
            const double bound = reference + 0.002 * double(d.triangles) + 2.0;
            std::cout << "\n";
            EXPECT_GT(moved, 0.03f * rig.height) << p.name << ": the pose must move the skin";
            // No limb joint turns about its own bone by much (most_twisted_limb_joint).
            const auto [twisted, twist] = most_twisted_limb_joint(rig, state, skin);
            std::cout << "  the most twisted limb joint: " << twisted << ", " << twist << " degrees\n";
            EXPECT_LT(twist, kMostTwist) << p.name << ": " << twisted;
            EXPECT_LE(double(d.bad()), bound) << p.name;
        }
    }
}
