// A chain's end only aims its parent's bone: after the fit, on every shared character, no
// tail bone turns back on the one before it. (The Stegosaurus's tail tip, off the end beyond
// its spikes, was pulled inside to the middle of a level section in front of the last two tail
// joints: the last bone ran back along the one before it, 176 degrees, and the two shared the
// spikes, which sheared as the tail curled.)
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

using namespace rs;

namespace {

struct Turn {
    float degrees = 0.0f;
    std::string at;  // the joint where the chain turns most
    int bones = 0;
};

// The largest turn between consecutive bones of the tail chain: each bone between two tail
// widgets (module type "tail") against the bone that leads to its start, from the hips for the
// first.
Turn sharpest_tail_turn(const WidgetSet& set) {
    Turn sharpest;
    for (const Widget& w : set.widgets) {
        const int parent = set.find(w.def.parent);
        if (w.def.type != "tail" || parent < 0 || set.widgets[size_t(parent)].def.type != "tail") continue;
        const int grand = set.find(set.widgets[size_t(parent)].def.parent);
        ++sharpest.bones;
        if (grand < 0) continue;
        const glm::vec3 bone = w.position - set.widgets[size_t(parent)].position;
        const glm::vec3 before = set.widgets[size_t(parent)].position - set.widgets[size_t(grand)].position;
        if (glm::length(bone) <= 0.0f || glm::length(before) <= 0.0f) continue;
        const float c = glm::dot(glm::normalize(bone), glm::normalize(before));
        const float degrees = glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
        if (degrees > sharpest.degrees) sharpest.degrees = degrees, sharpest.at = set.widgets[size_t(parent)].def.name;
    }
    return sharpest;
}

}  // namespace

TEST(FitChainEnds, NoTailTurnsBackOnItself) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int tails = 0;
    for (const test::SharedCharacter& ch : characters) {
        const Turn t = sharpest_tail_turn(test::open_character(ch).project.widgets);
        if (t.bones < 2) continue;  // no tail
        ++tails;
        std::printf("%-45s tail of %d bones, sharpest turn %.1f degrees at %s\n", ch.name.c_str(), t.bones, t.degrees, t.at.c_str());
        EXPECT_LT(t.degrees, 90.0f) << ch.name << " at " << t.at;
    }
    EXPECT_GE(tails, 10);  // the quadrupeds and the T-rex
}

// A jaw is shorter than the head it hangs from: its end, pulled inside from under the chin,
// stays by the head. (makehuman's went to the centre of the body's side profile, in the chest,
// a jaw bone 2.0 times the head's length that took a share of the breasts.)
TEST(FitChainEnds, TheJawEndStaysByTheHead) {
    const std::vector<test::SharedCharacter> characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int jaws = 0;
    for (const test::SharedCharacter& ch : characters) {
        const WidgetSet set = test::open_character(ch).project.widgets;
        const auto at = [&](const char* name) { return set.widgets[size_t(set.find(name))].position; };
        if (set.find("C_jawEnd_wdg") < 0 || set.find("C_headEnd_wdg") < 0) continue;
        ++jaws;
        const float ratio = glm::length(at("C_jawEnd_wdg") - at("C_jaw_wdg")) / glm::length(at("C_headEnd_wdg") - at("C_head_wdg"));
        std::printf("%-45s jaw %.2f of the head's length\n", ch.name.c_str(), ratio);
        EXPECT_LT(ratio, 1.0f) << ch.name;
    }
    EXPECT_EQ(jaws, 16);
}
