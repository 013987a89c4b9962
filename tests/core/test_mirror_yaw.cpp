// A character modelled turned off the axes about up (core/geom/mirror_yaw.h): every shared
// character standing square stays exactly as it is, whichever way it faces; turned by 2 to 44
// degrees either way, the turn is found to 0.01 degrees; and opened from such an OBJ, it is
// squared, fitted as the square file is, and its project opens it so again.
#include "core/geom/mirror_yaw.h"
#include "core/base/input_error.h"
#include "core/fit/facing.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cmath>
#include <cstdio>

using namespace rs;

TEST(MirrorYaw, EverySharedCharacterSquareStaysAndTurnedOffTheAxesIsFoundWhicheverWayItFaces) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    float most_square_gain = -1.0f, least_turned_gain = 2.0f, worst_error = 0.0f;
    for (const test::SharedCharacter& ch : characters) {
        const Mesh front = test::character_mesh(ch);
        for (int k = 0; k < 4; ++k) {
            SCOPED_TRACE(ch.name + " facing turned " + std::to_string(90 * k));
            Mesh square = front;
            turn_about_up(square, k);
            const MirrorYaw as_is = find_mirror_yaw(square);
            EXPECT_EQ(as_is.degrees, 0.0f);
            most_square_gain = std::max(most_square_gain, as_is.match - as_is.square_match);
            for (float by : {2.0f, -3.0f, 7.0f, 11.5f, -25.0f, 38.0f, -44.0f}) {
                Mesh turned = square;
                yaw_about_up(turned, by);
                const MirrorYaw found = find_mirror_yaw(turned);
                EXPECT_NEAR(found.degrees, -by, 0.01f) << "turned by " << by;
                least_turned_gain = std::min(least_turned_gain, found.match - found.square_match);
                worst_error = std::max(worst_error, std::fabs(found.degrees + by));
            }
        }
    }
    std::printf("square: a turn gains at most %.3f; turned 2 to 44 degrees: at least %.3f (the margin %.2f); worst error %.4f degrees\n",
                most_square_gain, least_turned_gain, kYawMargin, worst_error);
    EXPECT_LT(most_square_gain, kYawMargin);
    EXPECT_GE(least_turned_gain, kYawMargin);
}

TEST(MirrorYaw, ACharacterModelledTurnedOffTheAxesOpensSquareFittedAsTheSquareFile) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    float worst = 0.0f;
    std::string worst_name;
    int loose = 0;  // cases off by more than 0.02% of the diagonal
    for (const test::SharedCharacter& ch : characters) {
        const Mesh front = test::character_mesh(ch);
        const std::string dir = test::temp_dir();
        const Scene square = open_scene(test::write_obj(front, dir + "/square.obj"));
        EXPECT_EQ(square.project.yaw, 0.0f) << ch.name;
        for (float by : {11.5f, -30.0f}) {
            SCOPED_TRACE(ch.name + " turned by " + std::to_string(by));
            Mesh turned = front;
            yaw_about_up(turned, by);
            const Scene s = open_scene(test::write_obj(turned, dir + "/turned.obj"));
            EXPECT_NEAR(s.project.yaw, -by, 0.01f);
            EXPECT_EQ(s.project.turn, square.project.turn);
            EXPECT_EQ(s.project.template_name, square.project.template_name);
            ASSERT_FALSE(s.fit.notes.empty());
            EXPECT_EQ(s.fit.notes[0].rfind("turned ", 0), 0u) << s.fit.notes[0];
            const float gap = test::worst_widget_gap(square.project, s.project) / glm::length(square.bounds.size());
            if (gap > worst) worst = gap, worst_name = ch.name;
            if (gap > 2e-4f) std::printf("%s turned by %g: the widgets up to %.4f of the diagonal off\n", ch.name.c_str(), by, gap);
            loose += gap > 2e-4f;
            EXPECT_LT(gap, 0.03f);
        }
    }
    std::printf("the widgets of the turned files: at most %.5f of the diagonal from the square file's (%s)\n", worst, worst_name.c_str());
    // Squared again, a character is off square by up to a few thousandths of a degree, which
    // moves most fits by nothing visible (under 0.02% of the diagonal), but breaks two ties
    // in the fit: Quaternius George's head has a column of sections of one width where the
    // neck (the narrowest) is sought, so its neck and head move 2.5% of the diagonal (turned
    // by a ten-thousandth of a degree alone, it does the same), and the Stegosaurus's second
    // ear joints move 1.7% turned by -30.
    EXPECT_LE(loose, 3);
}

TEST(MirrorYaw, TheProjectKeepsTheYawAndOpensTheMeshSquareAgain) {
    RS_REQUIRE_SHARED_ASSET(spot, "spot.obj");
    const std::string turned = test::moved_obj(spot, [](glm::vec3 p) { return yawed(p, 20.0f); }, "yaw20");
    const Scene s = open_scene(turned);
    EXPECT_NEAR(s.project.yaw, -20.0f, 0.01f);
    const std::string path = test::temp_dir() + "/spot_yaw.rig.json";
    save_project(s.project, path);
    EXPECT_NE(test::read_file(path).find("\"yaw\""), std::string::npos);
    const Scene again = open_scene(path);
    EXPECT_EQ(again.project.yaw, s.project.yaw);
    ASSERT_EQ(again.mesh.vertex_count(), s.mesh.vertex_count());
    for (size_t v = 0; v < s.mesh.vertex_count(); ++v) ASSERT_LT(glm::length(again.mesh.positions[v] - s.mesh.positions[v]), 1e-6f);
}

TEST(MirrorYaw, AProjectWithAYawOfMoreThanAnEighthTurnIsRefusedNamingTheFile) {
    const std::string text = R"({"format": "rigstudio-project", "version": 2, "mesh": "m.obj", "axes": {"front": "+Z", "up": "+Y", "yaw": 60},
        "template": "biped", "widgets": [{"name": "C_root_wdg", "position": [0, 0, 0]}]})";
    try {
        project_from_json(text, "bad.rig.json");
        FAIL() << "accepted a yaw of 60 degrees";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find("bad.rig.json"), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("\"yaw\" is 60"), std::string::npos) << e.what();
    }
}
