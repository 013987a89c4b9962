// The viewport's GPU buffers follow the document by its revisions: showing a joint's heat map
// (a document command, no renderer flag) reaches the screen at the next sync, and hiding it
// too, while a sync with nothing changed uploads nothing new.
#include "core/document/document.h"
#include "render/document_buffers.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "support/test_support.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <thread>

using namespace rs;

TEST(DocumentBuffers, TheHeatMapFollowsTheDocumentsRevisions) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("biped"))) << doc.status();
    ASSERT_TRUE(doc.build_rig());
    for (int i = 0; i < 6000 && doc.weights_job(); ++i) {
        doc.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(doc.weights().has_value()) << doc.status();
    const int size = 600;
    GLFWwindow* window = create_gl_window(size, size, "document buffers test", false);
    {
        SceneRenderer renderer;
        DocumentBuffers buffers;
        Camera camera;
        camera.set_view(View::Front);
        camera.frame(doc.scene().bounds);
        DrawOptions draw;
        draw.xray = false;
        draw.show_grid = false;
        draw.show_widgets = false;
        draw.skin_matrices = &doc.skin_matrices();
        const Skeleton& skel = doc.rig()->skeleton;
        // The middle of the left thigh, beside the bone line (as RenderHeat looks).
        const glm::vec3 p = glm::mix(skel.joints[skel.find("L_hip_jnt")].position(), skel.joints[skel.find("L_knee_jnt")].position(), 0.5f);
        const glm::vec3 s = camera.project(p, size, size);
        auto thigh = [&] {
            buffers.sync(doc, renderer);
            const Image img = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, camera, size, size, draw);
            const size_t at = (size_t(s.y) * size + size_t(s.x) + 6) * 4;
            return glm::ivec3(img.rgba[at], img.rgba[at + 1], img.rgba[at + 2]);
        };
        const glm::ivec3 plain = thigh();
        EXPECT_LT(std::abs(plain.r - plain.b), 40) << plain.r << " " << plain.b;  // the grey body
        doc.show_heat(skel.find("L_hip_jnt"));
        const glm::ivec3 hot = thigh();
        EXPECT_GT(hot.r, 150) << hot.r << " " << hot.g << " " << hot.b;
        EXPECT_LT(hot.b, 80);
        EXPECT_EQ(thigh(), hot);  // nothing changed: the same picture
        doc.show_heat(-1);
        const glm::ivec3 off = thigh();
        EXPECT_EQ(off, plain);
    }
    glfwDestroyWindow(window);
}
