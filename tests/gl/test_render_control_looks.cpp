// The inactive side of an IK/FK limb as drawn (issue #17, item 3): rendered off-screen with
// the app's renderer, the FK arm's IK box shows in its side's blue as usual, in the dimmed
// colour when its look is Dimmed, and not at all when Hidden, while an active control next to
// it keeps its colour.
#include "core/document/ikfk_grab.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/rig_drawing.h"
#include "support/test_support.h"
#include "ui/control_picking.h"

#include <GLFW/glfw3.h>

#include <algorithm>

using namespace rs;

namespace {

constexpr int kW = 900, kH = 900;

glm::vec3 pixel(const Image& img, glm::ivec2 p) {
    const unsigned char* c = &img.rgba[(size_t(p.y) * img.width + p.x) * 4];
    return glm::vec3(c[0], c[1], c[2]) / 255.0f;
}

// The nearest colour to `want` among the 3x3 pixels around `p` (a 1 px line may round either way).
float distance(const Image& img, glm::ivec2 p, const glm::vec4& want) {
    float best = 1e9f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const glm::ivec2 q = glm::clamp(p + glm::ivec2(dx, dy), glm::ivec2(0), glm::ivec2(img.width - 1, img.height - 1));
            best = std::min(best, glm::length(pixel(img, q) - glm::vec3(want)));
        }
    return best;
}

}  // namespace

TEST(GlControlLooks, DimmedAndHiddenAsDrawn) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    const RigPose rest = rest_pose(rig);
    RigState state;
    state.resize(rig);
    evaluate(rig, rest, state);
    const std::vector<bool> inactive = inactive_controls(rig, rest);
    const int arm_ik = rig.find_control("L_armIk_ctrl"), leg_ik = rig.find_control("L_legIk_ctrl");
    ASSERT_TRUE(inactive[arm_ik]);
    ASSERT_FALSE(inactive[leg_ik]);
    Camera camera;
    camera.set_view(View::Front);
    camera.frame(scene.bounds);

    // Pixels on a curve, clear of every other control's curve by 4 px.
    auto points = [&](int c) {
        std::vector<glm::ivec2> out;
        std::vector<glm::vec3> segments, other;
        control_curve_segments(rig.controls[c], state.world[rig.controls[c].node], segments);
        for (size_t i = 0; i + 1 < segments.size(); i += 2) {
            const glm::vec3 s = camera.project(glm::mix(segments[i], segments[i + 1], 0.5f), kW, kH);
            const glm::ivec2 p(int(std::lround(s.x)), int(std::lround(s.y)));
            bool alone = p.x >= 0 && p.y >= 0 && p.x < kW && p.y < kH;
            for (size_t o = 0; o < rig.controls.size() && alone; ++o) {
                if (int(o) == c) continue;
                other.clear();
                control_curve_segments(rig.controls[o], state.world[rig.controls[o].node], other);
                alone = screen_distance(other, camera, glm::vec2(p), kW, kH) >= 4.0f;
            }
            if (alone) out.push_back(p);
        }
        return out;
    };
    const std::vector<glm::ivec2> arm = points(arm_ik), leg = points(leg_ik);
    ASSERT_GE(arm.size(), 3u);
    ASSERT_GE(leg.size(), 3u);

    GLFWwindow* window = create_gl_window(kW, kH, "control looks test", false);
    std::vector<Image> images;
    {
        SceneRenderer renderer;
        renderer.set_mesh(scene.mesh);
        for (ControlLook look : {ControlLook::Normal, ControlLook::Dimmed, ControlLook::Hidden}) {
            std::vector<ControlLook> looks(rig.controls.size(), ControlLook::Normal);
            for (size_t c = 0; c < looks.size(); ++c)
                if (inactive[c]) looks[c] = look;
            DrawOptions draw;
            draw.rig = &rig;
            draw.rig_state = &state;
            draw.xray = false;
            draw.control_looks = &looks;
            images.push_back(render_offscreen(renderer, scene.project.widgets, scene.bounds, camera, kW, kH, draw));
        }
    }
    glfwDestroyWindow(window);
    const glm::vec4 blue = control_color(rig.controls[arm_ik], false), dim = dimmed(blue);
    int normal = 0, dimmed_seen = 0, hidden = 0, leg_kept = 0;
    for (glm::ivec2 p : arm) {
        normal += distance(images[0], p, blue) < 0.2f;
        dimmed_seen += distance(images[1], p, dim) < 0.12f && distance(images[1], p, blue) > 0.3f;
        hidden += distance(images[2], p, blue) > 0.3f && distance(images[2], p, dim) > 0.12f;
    }
    for (glm::ivec2 p : leg) leg_kept += distance(images[1], p, control_color(rig.controls[leg_ik], false)) < 0.2f;
    EXPECT_GE(normal, int(arm.size()) * 3 / 4);
    EXPECT_GE(dimmed_seen, int(arm.size()) * 3 / 4);
    EXPECT_GE(hidden, int(arm.size()) * 3 / 4);
    EXPECT_GE(leg_kept, int(leg.size()) * 3 / 4);
}
