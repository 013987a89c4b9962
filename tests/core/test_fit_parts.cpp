// Reading the body from its cross-sections: legs, kind, tail, ears and a horizontal torso on
// every shared character.
#include "core/fit/body_parts.h"
#include "core/fit/horizontal_torso.h"
#include "core/io/mesh_load.h"
#include "support/test_support.h"


namespace {

struct Kind {
    const char* file;
    const char* front;  // the file's front axis
    const char* kind;
    bool tail;  // a biped that needs the tail part (the quadruped template has a tail already)
    bool ears = false;        // a biped whose skull has long appendages (ears, antennae)
    bool horizontal = false;  // a biped carried horizontally
};

const Kind kKinds[] = {
    {"Fox.glb", "+Z", "quadruped", false},
    {"Quaternius_Wolf.glb", "+Z", "quadruped", false},
    {"Quaternius_ShibaInu.glb", "+Z", "quadruped", false},
    {"spot.obj", "-Z", "quadruped", false},
    {"CesiumMan.glb", "+Z", "biped", false},
    {"RiggedFigure.glb", "+Z", "biped", false},
    {"Quaternius_ModularMen_Casual.glb", "+Z", "biped", false},
    {"Quaternius_Bull.glb", "+Z", "quadruped", false},
    {"Quaternius_Husky.glb", "+Z", "quadruped", false},
    {"Quaternius_Donkey.glb", "+Z", "quadruped", false},
    {"Quaternius_Stegosaurus.glb", "+Z", "quadruped", false},
    {"Quaternius_Rat.glb", "+Z", "quadruped", false},
    {"Quaternius_Trex.glb", "+Z", "biped", true, false, true},
    {"Quaternius_George.glb", "+Z", "biped", false, true},  // two antennae
    {"Quaternius_platformer_game_Character.glb", "+Z", "biped", false, true},
    {"makehuman_body.obj", "+Z", "biped", false},
};

TEST(FitParts, KindAndTailOfEveryCharacter) {
    for (const Kind& k : kKinds) {
        RS_REQUIRE_SHARED_ASSET(path, k.file);
        const rs::Mesh mesh = rs::load_mesh(path, rs::Axes{k.front, "+Y"});
        const rs::MeshSlicer slicer(mesh);
        const rs::BodyParts parts = rs::find_body_parts(slicer);
        ASSERT_EQ(parts.left_legs.size(), parts.kind == "quadruped" ? 2u : 1u) << k.file;
        ASSERT_EQ(parts.right_legs.size(), parts.left_legs.size()) << k.file;
        for (const auto* legs : {&parts.left_legs, &parts.right_legs})
            for (const rs::LimbTrack& t : *legs) {
                // Every leg is followed up from its foot until it joins the body, above the ankle.
                EXPECT_TRUE(t.joined) << k.file;
                EXPECT_GT(t.end_value - parts.ground, 0.1f * parts.height) << k.file;
                EXPECT_LT(t.end_value - parts.ground, 0.5f * parts.height) << k.file;
            }
        EXPECT_EQ(parts.kind, k.kind) << k.file;
        if (parts.kind != "biped") continue;
        EXPECT_EQ(parts.tail, k.tail) << k.file;
        EXPECT_EQ(parts.ears.found, k.ears) << k.file;
        if (parts.ears.found) {
            // Above the skull, in the top quarter, the two sides mirror images of each other.
            EXPECT_GT(parts.ears.base, parts.ground + 0.75f * parts.height) << k.file;
            const glm::vec3 l = parts.ears.left.samples.back().piece.centre, r = parts.ears.right.samples.back().piece.centre;
            EXPECT_NEAR(l.x, -r.x, 0.02f * parts.height) << k.file;
            EXPECT_NEAR(l.z, r.z, 0.02f * parts.height) << k.file;
        }
        const float crotch = 0.5f * (parts.left_legs[0].end_value + parts.right_legs[0].end_value);
        EXPECT_EQ(rs::torso_is_horizontal(slicer, parts, crotch), k.horizontal) << k.file;
    }
}

}  // namespace
