// `rigstudio render --rig`: the built rig's control curves appear where their evaluated
// transforms put them, in their side's colour (left blue, right red).
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/camera.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <algorithm>
#include <memory>

using namespace rs;

namespace {

constexpr int kW = 1000, kH = 1000;

bool is_side_color(const glm::ivec3& c, Side side) {
    if (side == Side::Left) return c.b > 190 && c.r < 140 && c.b - c.r > 80;
    return c.r > 190 && c.g < 120 && c.b < 120;
}

// Fraction of points along the box's edges with the side's colour within one pixel.
float box_edge_hits(const test::PngImage& png, const Camera& cam, const glm::mat4& world, float r, Side side) {
    glm::vec3 corner[8];
    for (int i = 0; i < 8; ++i) corner[i] = glm::vec3(world * glm::vec4(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? r : -r, 1.0f));
    const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    int hits = 0, total = 0;
    for (const auto& e : edges)
        for (float t : {0.3f, 0.5f, 0.7f}) {
            const glm::vec3 s = cam.project(glm::mix(corner[e[0]], corner[e[1]], t), kW, kH);
            bool hit = false;
            for (int dy = -1; dy <= 1 && !hit; ++dy)
                for (int dx = -1; dx <= 1 && !hit; ++dx) hit = is_side_color(png.at(int(s.x) + dx, int(s.y) + dy), side);
            hits += hit;
            ++total;
        }
    return float(hits) / float(total);
}

}  // namespace

TEST(RenderRig, IkControlBoxesWhereTheRigPutsThem) {
    const std::string out = test::temp_dir() + "/rig.png";
    const auto r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --rig --view front --size 1000x1000 --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const test::PngImage png = test::load_png(out);
    ASSERT_EQ(png.w, kW);

    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    RigState state;
    state.resize(rig);
    evaluate(rig, rest_pose(rig), state);
    Camera cam;
    cam.set_view(View::Front);
    cam.frame(scene.bounds);
    for (const char* name : {"L_armIk_ctrl", "R_armIk_ctrl", "L_legIk_ctrl", "R_legIk_ctrl"}) {
        const RigControl& c = rig.controls[rig.find_control(name)];
        const float hits = box_edge_hits(png, cam, state.world[c.node], c.size, c.side);
        EXPECT_GT(hits, 0.6f) << name;
        // The same box drawn in the other side's colour would not be there.
        EXPECT_LT(box_edge_hits(png, cam, state.world[c.node], c.size, c.side == Side::Left ? Side::Right : Side::Left), 0.2f) << name;
    }
    // A box moved by a tenth of the height is not where the pixels are: the check can fail.
    const RigControl& c = rig.controls[rig.find_control("L_legIk_ctrl")];
    glm::mat4 shifted = state.world[c.node];
    shifted[3] += glm::vec4(0.1f * rig.height, 0.0f, 0.0f, 0.0f);
    EXPECT_LT(box_edge_hits(png, cam, shifted, c.size, c.side), 0.3f);
}
