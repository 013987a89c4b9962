// Reading the body from its cross-sections: legs, kind and tail on every shared character.
#include "core/fit/body_parts.h"
#include "core/io/mesh_load.h"
#include "support/test_support.h"

#include <cstdio>

namespace {

struct Kind {
    const char* file;
    const char* front;  // the file's front axis
    const char* kind;
    bool tail;
};

const Kind kKinds[] = {
    {"Fox.glb", "+Z", "quadruped", true},
    {"Quaternius_Wolf.glb", "+Z", "quadruped", true},
    {"Quaternius_ShibaInu.glb", "+Z", "quadruped", true},
    {"spot.obj", "-Z", "quadruped", true},
    {"CesiumMan.glb", "+Z", "biped", false},
    {"RiggedFigure.glb", "+Z", "biped", false},
    {"Quaternius_ModularMen_Casual.glb", "+Z", "biped", false},
    {"Quaternius_Bull.glb", "+Z", "quadruped", true},
    {"Quaternius_Husky.glb", "+Z", "quadruped", true},
    {"Quaternius_Donkey.glb", "+Z", "quadruped", true},
    {"Quaternius_Stegosaurus.glb", "+Z", "quadruped", true},
    {"Quaternius_Rat.glb", "+Z", "quadruped", true},
    {"Quaternius_Trex.glb", "+Z", "biped", true},
    {"Quaternius_George.glb", "+Z", "biped", false},
    {"Quaternius_platformer_game_Character.glb", "+Z", "biped", false},
    {"makehuman_body.obj", "+Z", "biped", false},
};

TEST(FitParts, KindAndTailOfEveryCharacter) {
    for (const Kind& k : kKinds) {
        RS_REQUIRE_SHARED_ASSET(path, k.file);
        const rs::Mesh mesh = rs::load_mesh(path, rs::Axes{k.front, "+Y"});
        const rs::MeshSlicer slicer(mesh);
        const rs::BodyParts parts = rs::find_body_parts(slicer);
        std::printf("%-42s %-10s tail %d  %s\n", k.file, parts.kind.c_str(), parts.tail, parts.why.c_str());
        for (size_t i = 0; i < parts.left_legs.size(); ++i) {
            const rs::LimbTrack& t = parts.left_legs[i];
            if (t.samples.empty()) continue;
            std::printf("   leg %zu: %zu samples, top %.3f of height (joined %d), foot (%.3f %.3f)\n", i, t.samples.size(),
                        (t.end_value - parts.ground) / parts.height, t.joined, t.samples[0].piece.centre.x,
                        t.samples[0].piece.centre.z);
        }
        EXPECT_EQ(parts.kind, k.kind) << k.file;
        EXPECT_EQ(parts.tail, k.tail) << k.file;
    }
}

}  // namespace
