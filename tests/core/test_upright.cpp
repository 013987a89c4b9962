// Which axis is up, from the shape (core/fit/upright.h): every shared character standing stays
// as it is whichever way it faces, and laid down (as a +Z-up file reads +Y up) is stood up,
// except where its legs say nothing; a +Z-up OBJ of spot opens standing, facing +Z, fitted as
// the +Y-up file, and its project reads it so again; a +Z-up OBJ of a biped facing sideways
// opens standing and facing +Z.
#include "core/fit/upright.h"
#include "core/fit/facing.h"
#include "core/io/mesh_load.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <algorithm>
#include <cstdio>

using namespace rs;

namespace {

// A character standing +Y up, front +Z, as a +Z-up file with front -Y has it.
glm::vec3 lay_down(glm::vec3 p) { return {p.x, -p.z, p.y}; }

}  // namespace

TEST(Upright, EverySharedCharacterStandingStaysAndLyingFaceDownIsStoodUpWhicheverWayItFaces) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int lying_left = 0;
    float most_standing = 0.0f, least_lying = 1e30f;  // leg_reach read +Z up over read +Y up
    const auto ratio = [](const Mesh& m) {
        Mesh stood = m;
        stand_up(stood);
        return leg_reach(stood) / std::max(leg_reach(m), 1e-6f);
    };
    for (const test::SharedCharacter& ch : characters) {
        const Mesh front = test::character_mesh(ch);
        std::printf("%-42s", ch.name.c_str());
        for (int k = 0; k < 4; ++k) {
            SCOPED_TRACE(ch.name + " facing turned " + std::to_string(90 * k));
            Mesh standing = front;
            turn_about_up(standing, k);  // facing +Z, then +X, -Z and -X
            Mesh lying = standing;
            for (glm::vec3& p : lying.positions) p = lay_down(p);
            for (glm::vec3& n : lying.normals) n = lay_down(n);
            EXPECT_FALSE(find_upright(standing).z_up);
            const Upright up = find_upright(lying);
            const float standing_ratio = ratio(standing), lying_ratio = ratio(lying);
            std::printf(" %5.2f %5.2f%s", standing_ratio, lying_ratio, up.z_up ? "" : " (left lying)");
            most_standing = std::max(most_standing, standing_ratio);
            if (up.z_up) least_lying = std::min(least_lying, lying_ratio);
            lying_left += !up.z_up;
            Mesh stood = lying;
            stand_up(stood);
            for (size_t v = 0; v < stood.positions.size(); v += 11) ASSERT_LT(glm::length(stood.positions[v] - standing.positions[v]), 1e-5f);
        }
        std::printf("\n");
    }
    std::printf("read +Z up over read +Y up: standing at most %.2f, lying (stood up) at least %.2f; the margin %.1f\n", most_standing,
                least_lying, kUprightMargin);
    // Left lying: Quaternius George face down either way (its legs are short and its arms touch
    // the ground as far up; on its side it is stood up), and the Stegosaurus laid with its front
    // at +Y (read +Y up it stands on its tail, whose spikes reach 0.54 as high as its legs).
    EXPECT_LE(lying_left, 3);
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

TEST(Upright, AZUpObjOfABipedFacingSidewaysOpensStandingAndFacingFront) {
    const std::string body = test::shared_asset("makehuman_body.obj");
    if (body.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    // The body faces +Z in its file; turned a quarter about up it faces +X, then laid down as a
    // +Z-up file has it. Read +Y up, its mirror plane is across Z, where the plane x = 0 cut
    // through both feet and no legs were found either way: it was left lying.
    const auto sideways_z_up = [](glm::vec3 p) { return lay_down({p.z, p.y, -p.x}); };
    const Scene y = open_scene(body), z = open_scene(test::moved_obj(body, sideways_z_up, "sideways_z_up"));
    EXPECT_EQ(z.project.axes.up, "+Z");
    EXPECT_EQ(z.project.turn, 3);  // facing +X once stood up: turned 270 degrees (each quarter takes +X to -Z)
    ASSERT_EQ(z.mesh.vertex_count(), y.mesh.vertex_count());
    const float diagonal = glm::length(y.bounds.size());
    for (size_t v = 0; v < y.mesh.vertex_count(); ++v) ASSERT_LT(glm::length(z.mesh.positions[v] - y.mesh.positions[v]), 1e-5f * diagonal);
    ASSERT_EQ(z.project.widgets.widgets.size(), y.project.widgets.widgets.size());
    for (size_t w = 0; w < y.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(z.project.widgets.widgets[w].position - y.project.widgets.widgets[w].position), 1e-4f * diagonal)
            << y.project.widgets.widgets[w].def.name;
}
