// Picking what is drawn: the rig is rendered off-screen with the app's renderer, and at
// pixels where a control's curve shows in its colour, picking returns that control, also
// for controls inside the body (they are drawn and picked over it).
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/rig_drawing.h"
#include "support/test_support.h"
#include "ui/control_picking.h"

#include <GLFW/glfw3.h>

using namespace rs;

namespace {

constexpr int kW = 900, kH = 900;

glm::ivec3 pixel(const Image& img, int x, int y) {
    const unsigned char* p = &img.rgba[(size_t(y) * img.width + x) * 4];
    return {p[0], p[1], p[2]};
}

bool looks_like(const glm::ivec3& c, const glm::vec4& want) {
    return glm::length(glm::vec3(c) - glm::vec3(want) * 255.0f) < 60.0f;
}

}  // namespace

TEST(GlPicking, ClickingWhereAControlIsDrawnSelectsIt) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    RigState state;
    state.resize(rig);
    evaluate(rig, rest_pose(rig), state);
    GLFWwindow* window = create_gl_window(kW, kH, "picking test", false);
    Image img;
    Camera camera;
    camera.set_view(View::Front);
    camera.frame(scene.bounds);
    {
        SceneRenderer renderer;
        renderer.set_mesh(scene.mesh);
        DrawOptions draw;
        draw.rig = &rig;
        draw.rig_state = &state;
        draw.xray = false;  // an opaque body: the controls inside it must still show and pick
        img = render_offscreen(renderer, scene.project.widgets, scene.bounds, camera, kW, kH, draw);
    }
    glfwDestroyWindow(window);
    int checked = 0;
    for (const char* name : {"L_legIk_ctrl", "R_legIk_ctrl", "L_armIk_ctrl", "C_chest_ctrl", "C_hips_ctrl", "L_shoulderFk_ctrl"}) {
        const int c = rig.find_control(name);
        ASSERT_GE(c, 0) << name;
        const RigControl& ctrl = rig.controls[c];
        std::vector<glm::vec3> segments;
        control_curve_segments(ctrl, state.world[ctrl.node], segments);
        // Where another control's curve crosses this one, either pick is right: use points
        // at least 4 pixels from every other curve.
        auto alone = [&](glm::vec2 p) {
            std::vector<glm::vec3> other;
            for (size_t o = 0; o < rig.controls.size(); ++o) {
                if (int(o) == c) continue;
                other.clear();
                control_curve_segments(rig.controls[o], state.world[rig.controls[o].node], other);
                if (screen_distance(other, camera, p, kW, kH) < 4.0f) return false;
            }
            return true;
        };
        // The first such point along the curve that is drawn in the control's colour.
        bool found = false;
        for (size_t i = 0; i + 1 < segments.size() && !found; i += 2)
            for (float t : {0.5f, 0.3f, 0.7f}) {
                const glm::vec3 s = camera.project(glm::mix(segments[i], segments[i + 1], t), kW, kH);
                const int x = int(std::lround(s.x)), y = int(std::lround(s.y));
                if (x < 0 || y < 0 || x >= kW || y >= kH || !alone({float(x), float(y)}) ||
                    !looks_like(pixel(img, x, y), control_color(ctrl, false)))
                    continue;
                EXPECT_EQ(pick_control(rig, state, camera, {float(x), float(y)}, kW, kH), c) << name << " at " << x << "," << y;
                found = true;
                break;
            }
        EXPECT_TRUE(found) << name << " is not drawn where its curve projects";
        checked += found;
    }
    EXPECT_EQ(checked, 6);
    // A pixel of the plain background picks nothing.
    EXPECT_TRUE(looks_like(pixel(img, 5, 5), glm::vec4(0.20f, 0.21f, 0.23f, 1.0f)));
    EXPECT_EQ(pick_control(rig, state, camera, {5.0f, 5.0f}, kW, kH), -1);
}
