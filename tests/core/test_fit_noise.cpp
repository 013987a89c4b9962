// The fit on a character that is not exactly mirror-symmetric (a sculpt, a scan, an edit on one
// side): every shared character with its vertices moved at random by up to 0.05% of its
// diagonal (three seeds) is still fitted (not skipped), with the same template and widgets,
// its root on the ground between the feet where the exact mesh puts it; and in every fit the
// root (the placement control's joint) stays on the ground.
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cstdio>
#include <random>

using namespace rs;

namespace {

Mesh shaken(const Mesh& m, float amount, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Mesh out = m;
    for (glm::vec3& p : out.positions) p += amount * glm::vec3(u(rng), u(rng), u(rng));
    return out;
}

bool skipped(const Scene& s) {
    for (const std::string& n : s.fit.notes)
        if (n.rfind("fit skipped", 0) == 0) return true;
    return false;
}

glm::vec3 at(const Scene& s, const std::string& name) { return s.project.widgets.widgets[size_t(s.project.widgets.find(name))].position; }

}  // namespace

TEST(FitNoise, EverySharedCharacterShakenByAFewTenThousandthsIsFittedAsItIsExactly) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    for (const test::SharedCharacter& ch : characters) {
        const Mesh mesh = test::character_mesh(ch);
        const float diagonal = glm::length(compute_bounds(mesh).size());
        const std::string dir = test::temp_dir();
        const Scene exact = open_scene(test::write_obj(mesh, dir + "/exact.obj"));
        ASSERT_FALSE(skipped(exact)) << ch.name;
        // The root: on the ground (the bounds' bottom, within a step of the legs' sections),
        // on the mirror plane.
        EXPECT_EQ(at(exact, "C_root_wdg").x, 0.0f) << ch.name;
        EXPECT_NEAR(at(exact, "C_root_wdg").y, exact.bounds.min.y, 0.01f * exact.bounds.size().y) << ch.name;
        std::printf("%-42s", ch.name.c_str());
        for (unsigned seed = 1; seed <= 3; ++seed) {
            SCOPED_TRACE(ch.name + " seed " + std::to_string(seed));
            const Scene s = open_scene(test::write_obj(shaken(mesh, 5e-4f * diagonal, seed), dir + "/shaken.obj"));
            EXPECT_FALSE(skipped(s));
            EXPECT_EQ(s.project.template_name, exact.project.template_name);
            ASSERT_EQ(s.project.widgets.size(), exact.project.widgets.size());
            EXPECT_LT(glm::length(at(s, "C_root_wdg") - at(exact, "C_root_wdg")), 0.005f * diagonal);
            std::printf(" %.3f", test::worst_widget_gap(exact.project, s.project) / diagonal);
        }
        std::printf("  (the farthest widget from the exact fit's, of the diagonal)\n");
    }
}
