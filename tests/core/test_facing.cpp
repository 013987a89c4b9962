// Which way a character faces, from its shape (core/fit/facing.h): every shared character,
// turned each quarter about up, is turned back to face +Z where its shape has a front-to-back
// cue, and at least put square (front or back to +Z) where it has none; spot, which faces -Z in
// its file, opens facing +Z and fits as it does with --front -Z; the project keeps the turn.
#include "core/base/input_error.h"
#include "core/fit/facing.h"
#include "core/geom/mirror_plane.h"
#include "core/io/mesh_load.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cmath>
#include <cstdio>
#include <iostream>

using namespace rs;

namespace {

bool has_cue(const Facing& f) { return f.why.find("nothing in its shape") == std::string::npos; }

}  // namespace

TEST(Facing, EverySharedCharacterTurnedAnyQuarterIsTurnedBackToFaceFront) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int without_cue = 0;
    for (const test::SharedCharacter& ch : characters) {
        const Mesh facing_front = test::character_mesh(ch);
        bool cue = true;
        for (int k = 0; k < 4; ++k) {
            SCOPED_TRACE(ch.name + " turned " + std::to_string(90 * k));
            Mesh mesh = facing_front;
            turn_about_up(mesh, k);
            const Facing f = find_facing(mesh);
            if (k == 0) std::cout << ch.name << ": " << f.why << "\n";
            EXPECT_EQ((f.quarter_turns + k) % 2, 0);  // square: its mirror plane across X
            if (has_cue(f)) {
                EXPECT_EQ((f.quarter_turns + k) % 4, 0);
            }
            cue = cue && has_cue(f);
        }
        without_cue += !cue;
    }
    // platformer Character's feet are round blobs and it is a biped: nothing tells its front.
    EXPECT_LE(without_cue, 1);
}

// The ends' cue (a quadruped's head carried higher than its tail) decides only where the feet
// say nothing (spot, Stegosaurus); on the quadrupeds whose feet decide, it is measured here too:
// where it clears kEndsCue it must agree with the feet, so that the order of the cues matters
// on none of them.
TEST(Facing, OnEveryQuadrupedTheEndsCueAgreesWithTheFeetWhereBothSpeak) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int quadrupeds = 0, both = 0, ends_only = 0;
    for (const test::SharedCharacter& ch : characters) {
        const Facing f = find_facing(test::character_mesh(ch));
        if (!f.quadruped) continue;
        ++quadrupeds;
        const bool feet_speak = std::fabs(f.feet) >= kFeetCue, ends_speak = std::fabs(f.ends) >= kEndsCue;
        std::printf("%-28s feet %+.3f, ends %+.2f\n", ch.name.c_str(), double(f.feet), double(f.ends));
        EXPECT_TRUE(feet_speak || ends_speak) << ch.name;
        if (feet_speak && ends_speak) {
            ++both;
            EXPECT_EQ(f.feet > 0.0f, f.ends > 0.0f) << ch.name;
        }
        ends_only += !feet_speak && ends_speak;
    }
    std::printf("%d quadrupeds: both cues speak on %d, the ends alone on %d\n", quadrupeds, both, ends_only);
    EXPECT_GE(quadrupeds, 9);
}

TEST(Facing, ASidewaysCharacterStandingOffCentreIsTurnedAndItsMirrorPlaneFound) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    Mesh mesh = load_mesh(spot, Axes{"-Z", "+Y"});
    shift_x(mesh, 0.3f);         // off centre to its left
    turn_about_up(mesh, 1);      // then facing +X, its left at -Z
    const Facing f = find_facing(mesh);
    EXPECT_EQ(f.quarter_turns, 3);
    EXPECT_NEAR(f.mirror_x, 0.3f, 1e-4f);  // turned back, the plane is where it was moved
}

TEST(Facing, TurningAMeshFourQuartersBringsItBackExactly) {
    Mesh mesh;
    mesh.positions = {{1, 2, 3}, {-4, 5, 0.5f}};
    mesh.normals = {{1, 0, 0}, {0, 0, 1}};
    Mesh turned = mesh;
    turn_about_up(turned, 1);
    EXPECT_EQ(turned.positions[0], glm::vec3(3, 2, -1));  // +X goes to -Z, +Z to +X
    EXPECT_EQ(turned.normals[1], glm::vec3(1, 0, 0));
    turn_about_up(turned, 3);
    EXPECT_EQ(turned.positions[1], mesh.positions[1]);
    turn_about_up(turned, -1);
    EXPECT_EQ(turned.positions[0], glm::vec3(-3, 2, 1));
}

TEST(Facing, SpotOpensFacingFrontWithoutAxesAndItsProjectKeepsTheTurn) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    OpenOptions given;
    given.axes = Axes{"-Z", "+Y"};
    const Scene told = open_scene(spot, given);
    const Scene found = open_scene(spot);
    EXPECT_EQ(told.project.turn, 0);
    EXPECT_EQ(found.project.turn, 2);
    ASSERT_FALSE(found.fit.notes.empty());
    EXPECT_EQ(found.fit.notes.front().rfind("turned 180 degrees about up to face +Z", 0), 0u) << found.fit.notes.front();
    ASSERT_EQ(found.mesh.vertex_count(), told.mesh.vertex_count());
    for (size_t v = 0; v < found.mesh.vertex_count(); ++v) ASSERT_LT(glm::length(found.mesh.positions[v] - told.mesh.positions[v]), 1e-5f);
    EXPECT_EQ(found.project.template_name, "quadruped");
    ASSERT_EQ(found.project.widgets.widgets.size(), told.project.widgets.widgets.size());
    for (size_t w = 0; w < found.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(found.project.widgets.widgets[w].position - told.project.widgets.widgets[w].position), 1e-4f);
    // Saved, the turn is in the axes ("turn": 180) and reopening turns the mesh the same way.
    const std::string project = test::temp_dir() + "/spot.rig.json";
    save_project(found.project, project);
    EXPECT_NE(test::read_file(project).find("\"turn\": 180"), std::string::npos);
    const Scene reopened = open_scene(project);
    EXPECT_EQ(reopened.project.turn, 2);
    for (size_t v = 0; v < reopened.mesh.vertex_count(); v += 37) EXPECT_EQ(reopened.mesh.positions[v], found.mesh.positions[v]);
    // Given axes, the turn is the user's: none is added.
    OpenOptions plus_z;
    plus_z.axes = Axes{};
    EXPECT_EQ(open_scene(spot, plus_z).project.turn, 0);
}

TEST(Facing, AProjectWithATurnThatIsNotAQuarterIsRefusedNamingTheFile) {
    const std::string text = R"({"format": "rigstudio-project", "version": 2, "mesh": "m.obj", "axes": {"front": "+Z", "up": "+Y", "turn": 45},
        "template": "biped", "widgets": [{"name": "C_root_wdg", "position": [0, 0, 0]}]})";
    try {
        project_from_json(text, "bad.rig.json");
        FAIL() << "accepted a turn of 45 degrees";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find("bad.rig.json"), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("turn"), std::string::npos) << e.what();
    }
}
