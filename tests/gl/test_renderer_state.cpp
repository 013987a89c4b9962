// Two renderers in one context (the viewport's and a pose thumbnail's): drawing one, or
// destroying it, must not break the other's skinned mesh. The uniform buffer binding point
// is context state, so each renderer binds its own before it draws.
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "support/test_support.h"

#include <GLFW/glfw3.h>

using namespace rs;

namespace {

// Pixels that differ from the background: the mesh's coverage.
int covered(const Image& img) {
    int n = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        n += std::abs(int(img.rgba[i]) - 51) + std::abs(int(img.rgba[i + 1]) - 54) + std::abs(int(img.rgba[i + 2]) - 59) > 30;
    return n;
}

}  // namespace

TEST(GlRendererState, ASecondRendererDoesNotBreakTheFirstOnesSkinning) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
    const std::vector<glm::mat4> skin(rig.skeleton.joints.size(), glm::mat4(1.0f));  // rest: identity
    GLFWwindow* window = create_gl_window(400, 400, "renderer state test", false);
    {
        Camera camera;
        camera.set_view(View::Front);
        camera.frame(scene.bounds);
        DrawOptions draw;
        draw.xray = false;
        draw.show_grid = false;
        draw.show_widgets = false;
        draw.skin_matrices = &skin;
        SceneRenderer viewport;
        viewport.set_mesh(scene.mesh);
        viewport.set_skin(weights);
        const int before = covered(render_offscreen(viewport, scene.project.widgets, scene.bounds, camera, 400, 400, draw));
        {
            SceneRenderer other;  // made, used and destroyed in between, as a thumbnail's is
            other.set_mesh(scene.mesh);
            other.set_skin(weights);
            render_offscreen(other, scene.project.widgets, scene.bounds, camera, 64, 64, draw);
        }
        const int after = covered(render_offscreen(viewport, scene.project.widgets, scene.bounds, camera, 400, 400, draw));
        EXPECT_GT(before, 400 * 400 / 20);  // the body covers a good part of the view
        EXPECT_EQ(after, before);
    }
    glfwDestroyWindow(window);
}
