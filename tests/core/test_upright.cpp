// Which axis is up, from the shape (core/fit/upright.h): every shared character standing stays
// as it is, and laid face down (as a +Z-up file reads +Y up) is stood up, except where its legs
// say nothing; a +Z-up OBJ of spot opens standing, facing +Z, fitted as the +Y-up file, and its
// project reads it so again.
#include "core/fit/upright.h"
#include "core/io/mesh_load.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cstdio>

using namespace rs;

namespace {

// A character standing +Y up, front +Z, as a +Z-up file with front -Y has it.
glm::vec3 lay_down(glm::vec3 p) { return {p.x, -p.z, p.y}; }

}  // namespace

TEST(Upright, EverySharedCharacterStandingStaysAndLyingFaceDownIsStoodUp) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int lying_left = 0;
    for (const test::SharedCharacter& ch : characters) {
        SCOPED_TRACE(ch.name);
        const Mesh standing = test::character_mesh(ch);
        Mesh lying = standing;
        for (glm::vec3& p : lying.positions) p = lay_down(p);
        for (glm::vec3& n : lying.normals) n = lay_down(n);
        EXPECT_FALSE(find_upright(standing).z_up);
        const Upright up = find_upright(lying);
        std::printf("%-42s standing %.3f, lying %.3f%s\n", ch.name.c_str(), leg_reach(standing), leg_reach(lying), up.z_up ? "" : ": left lying");
        lying_left += !up.z_up;
        Mesh stood = lying;
        stand_up(stood);
        for (size_t v = 0; v < stood.positions.size(); v += 11) ASSERT_LT(glm::length(stood.positions[v] - standing.positions[v]), 1e-5f);
    }
    // Quaternius George's legs are short and its arms, lying, touch the ground as far up.
    EXPECT_LE(lying_left, 1);
}

TEST(Upright, AZUpObjOfSpotOpensStandingFittedAsTheYUpFileAndItsProjectReadsItSo) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    const std::string z_up = test::moved_obj(spot, lay_down, "z_up");
    const Scene y = open_scene(spot), z = open_scene(z_up);
    EXPECT_EQ(z.project.axes.up, "+Z");
    EXPECT_EQ(z.project.axes.front, "-Y");
    EXPECT_EQ(z.project.turn, y.project.turn);  // spot faces -Z in its file, +Y in the +Z-up one
    ASSERT_GE(z.fit.notes.size(), 2u);
    EXPECT_EQ(z.fit.notes[0].rfind("read +Z up, front -Y", 0), 0u) << z.fit.notes[0];
    EXPECT_EQ(z.fit.notes[1].rfind("turned 180 degrees", 0), 0u) << z.fit.notes[1];
    const float diagonal = glm::length(y.bounds.size());
    ASSERT_EQ(z.project.widgets.widgets.size(), y.project.widgets.widgets.size());
    for (size_t w = 0; w < y.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(z.project.widgets.widgets[w].position - y.project.widgets.widgets[w].position), 1e-4f * diagonal)
            << y.project.widgets.widgets[w].def.name;
    // Saved and opened again, the project's axes read it standing.
    const std::string project = test::temp_dir() + "/spot_z_up.rig.json";
    save_project(z.project, project);
    const Scene again = open_scene(project);
    ASSERT_EQ(again.mesh.vertex_count(), z.mesh.vertex_count());
    for (size_t v = 0; v < z.mesh.vertex_count(); ++v) ASSERT_LT(glm::length(again.mesh.positions[v] - z.mesh.positions[v]), 1e-6f);
    // Axes given are the user's: the same file read +Y up is left lying.
    OpenOptions given;
    given.axes = Axes{};
    EXPECT_EQ(open_scene(z_up, given).project.axes.up, "+Y");
}
