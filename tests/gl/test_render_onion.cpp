// The onion skin drawn (issue #15): the biped's left foot keyed at rest on frame 1 and moved out
// to the side on frame 21; at frame 11, with one ghost each side every 10 frames, the ghost of
// frame 21 shows green where the foot will be and the ghost of frame 1 red where it was, while
// the right foot, which never moves, the current ankle and the empty floor on the right show no
// tint at all, with the body opaque or x-ray; with the onion skin off the foot's future place is
// the plain background. With dual-quaternion skinning on (the mesh skinned on the CPU), the
// ghosts are skinned by DQS in the shader and land where the LBS ghosts do on this pose (a foot
// carried sideways, no twist: the two skinnings agree).
#include "core/document/onion_skin.h"
#include "render/document_buffers.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/onion_drawing.h"
#include "support/test_support.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace rs;

namespace {

constexpr int kSize = 600;

// Pixels within `radius` of `at` that are tinted: green (after) or red (before), not grey.
int tinted(const Image& img, glm::vec2 at, int radius, bool green) {
    int n = 0;
    for (int y = int(at.y) - radius; y <= int(at.y) + radius; ++y)
        for (int x = int(at.x) - radius; x <= int(at.x) + radius; ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            const unsigned char* p = &img.rgba[(size_t(y) * img.width + size_t(x)) * 4];
            const int r = p[0], g = p[1], b = p[2];
            n += green ? (g > r + 30 && g > b + 30) : (r > g + 30 && r > b + 30);
        }
    return n;
}

// The tinted pixels of one colour: their count and centroid.
struct Tint {
    int count = 0;
    glm::vec2 centroid{0.0f};
};

Tint tint_of(const Image& img, bool green) {
    Tint t;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (tinted(img, glm::vec2(float(x), float(y)), 0, green)) {
                ++t.count;
                t.centroid += glm::vec2(float(x), float(y));
            }
    if (t.count) t.centroid /= float(t.count);
    return t;
}

// The biped with its left foot keyed (linear) at rest on frame 1 and 0.2 heights out to the
// left on frame 21, the weights bound.
void key_foot_out(Document& doc) {
    ASSERT_TRUE(doc.open(bundled_sample("biped"))) << doc.status();
    ASSERT_TRUE(doc.build_rig());
    for (int i = 0; i < 6000 && doc.weights_job(); ++i) {
        doc.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(doc.weights().has_value()) << doc.status();
    const Rig& rig = *doc.rig();
    const int foot = rig.find_control("L_legIk_ctrl");
    ASSERT_GE(foot, 0);
    doc.set_key_interpolation(Interpolation::Linear);
    doc.select_control(foot);
    doc.set_frame(1.0f);
    doc.key_selected();
    doc.set_frame(21.0f);
    RigPose p = doc.pose();
    p.channels[foot].translate = glm::vec3(0.2f * rig.height, 0.0f, 0.0f);  // out to the left (+x)
    doc.set_pose(p, "foot out");
    doc.key_selected();
}

// One ghost 10 frames before and one 10 after.
OnionSettings one_ghost_each_side() {
    OnionSettings settings;
    settings.on = true;
    settings.before = settings.after = 1;
    settings.step = 10;
    return settings;
}

// The mesh alone, opaque, skinned on the GPU by the document's matrices.
DrawOptions opaque_skinned(const Document& doc) {
    DrawOptions draw;
    draw.xray = false;
    draw.show_grid = false;
    draw.show_widgets = false;
    draw.skin_matrices = &doc.skin_matrices();
    return draw;
}

}  // namespace

TEST(RenderOnion, WithDualQuaternionSkinningTheGhostsAreDrawnWhereTheLinearOnesAre) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Document doc;
    key_foot_out(doc);
    if (HasFatalFailure()) return;
    doc.set_frame(11.0f);
    Camera camera;
    camera.set_view(View::Front);
    camera.frame(doc.scene().bounds);
    GLFWwindow* window = create_gl_window(kSize, kSize, "onion dqs test", false);
    {
        SceneRenderer renderer;
        DocumentBuffers buffers;
        OnionSkin onion;
        const OnionSettings settings = one_ghost_each_side();
        DrawOptions draw = opaque_skinned(doc);  // LBS: the GPU skins the mesh and the ghosts
        buffers.sync(doc, renderer);
        const std::vector<GhostDraw> ghosts = ghost_draws(onion.ghosts(doc, settings), settings);
        ASSERT_EQ(ghosts.size(), 2u);
        draw.ghosts = &ghosts;
        const Image lbs = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, kSize, kSize, draw);
        // DQS, as the app draws it: the mesh skinned on the CPU and uploaded, the ghosts by the shader's DQS.
        doc.set_dual_quaternion(true);
        buffers.sync(doc, renderer);
        ASSERT_EQ(doc.skinned_positions().size(), doc.scene().mesh.vertex_count());
        draw.skin_matrices = nullptr;
        draw.ghosts_dual_quaternion = true;
        const std::vector<GhostDraw> dq_ghosts = ghost_draws(onion.ghosts(doc, settings), settings);
        ASSERT_EQ(dq_ghosts.size(), 2u);
        draw.ghosts = &dq_ghosts;
        const Image dqs = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, kSize, kSize, draw);
        save_png(dqs, test::temp_dir() + "/onion_dqs.png");
        save_png(lbs, test::temp_dir() + "/onion_lbs.png");
        for (bool green : {true, false}) {
            SCOPED_TRACE(green ? "after (green)" : "before (red)");
            const Tint l = tint_of(lbs, green), d = tint_of(dqs, green);
            std::printf("onion %s: LBS %d px centred at (%.1f, %.1f), DQS %d px centred at (%.1f, %.1f)\n",
                        green ? "after" : "before", l.count, l.centroid.x, l.centroid.y, d.count, d.centroid.x, d.centroid.y);
            EXPECT_GT(l.count, 200) << "the LBS ghost is missing: the scene is not what this test expects";
            EXPECT_GT(d.count, 200) << "no ghost drawn with DQS on";
            EXPECT_NEAR(float(d.count), float(l.count), 0.05f * float(l.count));
            EXPECT_LT(glm::distance(d.centroid, l.centroid), 3.0f) << "the DQS ghost is not where the LBS one is";
        }
    }
    glfwDestroyWindow(window);
}

TEST(RenderOnion, GhostsOfTheMovedFootAreTintedWhereItWasAndWillBe) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Document doc;
    ASSERT_NO_FATAL_FAILURE(key_foot_out(doc));
    const Rig& rig = *doc.rig();

    Camera camera;
    camera.set_view(View::Front);
    camera.frame(doc.scene().bounds);
    const int l_ankle = rig.skeleton.find("L_ankle_jnt"), r_ankle = rig.skeleton.find("R_ankle_jnt");
    const auto ankle_at = [&](float frame, int joint) {
        doc.set_frame(frame);
        return glm::vec2(camera.project(glm::vec3(joint_world(rig, doc.rig_state(), joint)[3]), kSize, kSize));
    };
    const glm::vec2 was = ankle_at(1.0f, l_ankle), will = ankle_at(21.0f, l_ankle), still = ankle_at(11.0f, r_ankle);
    const glm::vec2 now = ankle_at(11.0f, l_ankle);
    ASSERT_GT(glm::length(will - now), 25.0f) << "the foot should move well away between frames 11 and 21";
    ASSERT_GT(glm::length(was - now), 25.0f);
    // Where nothing is at any frame: the floor mirrored from the foot's future place, on the right.
    const glm::vec2 empty(2.0f * still.x - will.x, will.y);

    GLFWwindow* window = create_gl_window(kSize, kSize, "onion test", false);
    {
        SceneRenderer renderer;
        DocumentBuffers buffers;
        OnionSkin onion;
        const OnionSettings settings = one_ghost_each_side();
        DrawOptions draw = opaque_skinned(doc);
        buffers.sync(doc, renderer);
        const std::vector<GhostDraw> ghosts = ghost_draws(onion.ghosts(doc, settings), settings);
        ASSERT_EQ(ghosts.size(), 2u);
        draw.ghosts = &ghosts;
        const Image on = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, kSize, kSize, draw);
        draw.xray = true;  // the body see-through: still no ghost through it
        const Image xray = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, kSize, kSize, draw);
        draw.xray = false;
        draw.ghosts = nullptr;
        const Image off = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, kSize, kSize, draw);
        save_png(on, test::temp_dir() + "/onion.png");

        const int r = 5, area = (2 * r + 1) * (2 * r + 1);
        const int green_will = tinted(on, will, r, true), red_was = tinted(on, was, r, false);
        const int tint_still = tinted(on, still, r, true) + tinted(on, still, r, false);
        const int tint_empty = tinted(on, empty, r, true) + tinted(on, empty, r, false);
        const int tint_now = tinted(on, now, 2, true) + tinted(on, now, 2, false);
        const int off_will = tinted(off, will, r, true) + tinted(off, was, r, false);
        std::printf("onion: green at frame 21's ankle %d/%d, red at frame 1's %d/%d; tinted at the still foot %d, "
                    "the empty floor %d, the current ankle %d; with it off %d\n",
                    green_will, area, red_was, area, tint_still, tint_empty, tint_now, off_will);
        EXPECT_GT(green_will, area / 2) << "no green ghost where the foot will be";
        EXPECT_GT(red_was, area / 2) << "no red ghost where the foot was";
        EXPECT_EQ(tint_still, 0) << "the foot that never moves is tinted";
        EXPECT_EQ(tint_empty, 0);
        EXPECT_EQ(tint_now, 0) << "a ghost drawn over the current mesh";
        EXPECT_EQ(off_will, 0) << "ghosts with the onion skin off";
        const int xray_will = tinted(xray, will, r, true);
        const int xray_still = tinted(xray, still, r, true) + tinted(xray, still, r, false) + tinted(xray, now, 2, true) +
                               tinted(xray, now, 2, false);
        std::printf("onion, x-ray: green at frame 21's ankle %d, tinted at the still foot and the current ankle %d\n", xray_will,
                    xray_still);
        EXPECT_GT(xray_will, area / 2);
        EXPECT_EQ(xray_still, 0) << "a ghost seen through the x-ray body";
    }
    glfwDestroyWindow(window);
}
