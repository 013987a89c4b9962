// The character's mirror plane found and moved onto x = 0 (core/geom/mirror_plane.h): every
// shared character is already centred and stays where it is; moved off centre along X, each is
// found back and fits exactly as it does centred; a centred body with a prop in one hand keeps
// its plane; and a project remembers the move.
#include "core/geom/mirror_plane.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"
#include "support/weight_meshes.h"

#include <iostream>

using namespace rs;

namespace {

float diagonal(const Mesh& m) { return glm::length(compute_bounds(m).size()); }

}  // namespace

TEST(MirrorPlane, EverySharedCharacterIsFoundWhereverItStands) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    for (const test::SharedCharacter& ch : characters) {
        SCOPED_TRACE(ch.name);
        Mesh mesh = test::open_character(ch).mesh;
        const float d = diagonal(mesh);
        std::cout << ch.name << ": mirror match at x = 0 " << mirror_match(mesh, 0.0f) << "\n";
        EXPECT_EQ(find_mirror_plane(mesh), 0.0f);  // opened centred, it stays
        // Moved a fifth of its diagonal to the side (either way), it is found and moved back.
        for (float shift : {0.2f * d, -0.2f * d}) {
            Mesh moved = mesh;
            shift_x(moved, shift);
            EXPECT_LT(mirror_match(moved, 0.0f), 0.5f * mirror_match(mesh, 0.0f));
            EXPECT_NEAR(find_mirror_plane(moved), shift, 1e-4f * d);
        }
    }
}

TEST(MirrorPlane, ACentredBodyWithAPropInOneHandKeepsItsPlane) {
    // A body 0.6 wide on x = 0 and a staff (a quarter of its vertices, symmetric about its own
    // middle) held out to its left, from x = 0.5 to 1.1: the bounding box's centre is at 0.4.
    const Mesh body = test::fine_box({0.3f, 1.0f, 0.2f}, 8);
    const Mesh staff = test::fine_box({0.3f, 0.05f, 0.05f}, 4, {0.8f, 0.5f, 0.0f});
    const Mesh both = test::merged(body, staff);
    EXPECT_GT(compute_bounds(both).center().x, 0.2f);
    EXPECT_EQ(find_mirror_plane(both), 0.0f);
    // The same moved off centre: found at the body's plane, not the box's centre or the staff's.
    Mesh moved = both;
    shift_x(moved, 2.0f);
    EXPECT_NEAR(find_mirror_plane(moved), 2.0f, 1e-4f);
}

TEST(MirrorPlane, AnOffCentreCharacterFitsAsItDoesCentredAndItsProjectRemembers) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    OpenOptions o;
    o.axes = Axes{"-Z", "+Y"};
    const Scene centred = open_scene(spot, o);
    // 0.3 along the file's +X: spot faces -Z, so RigStudio's frame (turned to face +Z) has it
    // at x = -0.3.
    const Scene off = open_scene(test::shifted_obj(spot, 0.3f), o);
    EXPECT_NEAR(off.project.mirror_x, -0.3f, 1e-4f);
    ASSERT_EQ(off.mesh.vertex_count(), centred.mesh.vertex_count());
    for (size_t v = 0; v < off.mesh.vertex_count(); ++v) EXPECT_NEAR(off.mesh.positions[v].x, centred.mesh.positions[v].x, 1e-5f);
    ASSERT_EQ(off.project.widgets.widgets.size(), centred.project.widgets.widgets.size());
    float worst = 0.0f;
    for (size_t w = 0; w < off.project.widgets.widgets.size(); ++w)
        worst = std::max(worst, glm::length(off.project.widgets.widgets[w].position - centred.project.widgets.widgets[w].position));
    EXPECT_LT(worst, 1e-4f * diagonal(centred.mesh));
    EXPECT_EQ(off.fit.notes.front(), "the character's mirror plane was at x = -0.3 (after the axes' turn): moved to x = 0");
    // Saved and reopened, the project moves the mesh the same way.
    const std::string project = test::temp_dir() + "/spot_off.rig.json";
    save_project(off.project, project);
    const Scene reopened = open_scene(project);
    EXPECT_NEAR(reopened.project.mirror_x, -0.3f, 1e-6f);
    for (size_t v = 0; v < reopened.mesh.vertex_count(); v += 97) EXPECT_NEAR(reopened.mesh.positions[v].x, off.mesh.positions[v].x, 1e-6f);
}
