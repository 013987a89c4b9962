// Pose thumbnails: PNG bytes of the requested size, the skinned mesh in them, and a raised arm
// drawn where the pose puts it (and gone from where it was at rest).
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/pose_thumbnail.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <GLFW/glfw3.h>

using namespace rs;

namespace {

test::PngImage decode(const std::string& png) {
    const std::string path = test::temp_dir() + "/thumb.png";
    test::write_file(path, png);
    return test::load_png(path);
}

int differs_from_background(glm::ivec3 c) {
    const glm::ivec3 background(51, 54, 59);  // DrawOptions' default
    return std::abs(c.r - background.r) + std::abs(c.g - background.g) + std::abs(c.b - background.b);
}

// The camera the thumbnail uses, computed independently: the perspective (3/4) view framed on
// the CPU-skinned mesh.
Camera thumbnail_camera(const Scene& scene, const Rig& rig, const RigState& state, const SkinWeights& w) {
    const std::vector<glm::mat4> inverse_bind = inverse_bind_matrices(rig.skeleton);
    std::vector<glm::mat4> world, m(inverse_bind.size());
    for (size_t j = 0; j < inverse_bind.size(); ++j) world.push_back(joint_world(rig, state, int(j)));
    skinning_matrices(world, inverse_bind, m);
    std::vector<glm::vec3> p(scene.mesh.positions.size());
    skin_linear(w, m, scene.mesh.positions, {}, p, {});
    Bounds b{p[0], p[0]};
    for (const glm::vec3& v : p) b.min = glm::min(b.min, v), b.max = glm::max(b.max, v);
    Camera c;
    c.set_view(View::Persp);
    c.frame(b);
    return c;
}

}  // namespace

TEST(PoseThumbnail, RaisedArmIsDrawnWhereThePosePutsIt) {
    GLFWwindow* window = create_gl_window(64, 64, "thumbnail test", false);
    OpenOptions bounds_only;
    bounds_only.fit = false;  // the template's long T-pose arm: a 70 degree raise lifts the forearm a tenth of the height
    const Scene scene = open_scene(bundled_sample("biped"), bounds_only);
    const Rig rig = build_scene_rig(scene).result.rig;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
    RigPose raised = rest_pose(rig);
    raised.channels[rig.find_control("L_shoulderFk_ctrl")].rotate = {0.0f, 70.0f, 0.0f};
    const int size = 200;
    const std::string rest_png = render_pose_thumbnail(scene, rig, rest_pose(rig), weights, size);
    const std::string posed_png = render_pose_thumbnail(scene, rig, raised, weights, size);
    ASSERT_EQ(rest_png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const test::PngImage rest = decode(rest_png), posed = decode(posed_png);
    ASSERT_EQ(rest.w, size);
    ASSERT_EQ(rest.h, size);
    ASSERT_EQ(posed.w, size);
    ASSERT_EQ(128, decode(render_pose_thumbnail(scene, rig, rest_pose(rig), weights)).w) << "the default size";

    int mesh_pixels = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) mesh_pixels += differs_from_background(rest.at(x, y)) > 30;
    EXPECT_GT(mesh_pixels, size * size / 20) << "the character should fill a good part of the thumbnail";
    EXPECT_LT(mesh_pixels, size * size * 3 / 4);

    RigState s_rest, s_posed;
    s_rest.resize(rig);
    s_posed.resize(rig);
    evaluate(rig, rest_pose(rig), s_rest);
    evaluate(rig, raised, s_posed);
    const int elbow = rig.skeleton.find("L_elbow_jnt"), wrist = rig.skeleton.find("L_wrist_jnt");
    auto forearm = [&](const RigState& s) { return glm::mix(glm::vec3(joint_world(rig, s, elbow)[3]), glm::vec3(joint_world(rig, s, wrist)[3]), 0.5f); };
    ASSERT_GT(forearm(s_posed).y - forearm(s_rest).y, 0.1f * rig.height) << "the pose should raise the forearm";
    const Camera rest_cam = thumbnail_camera(scene, rig, s_rest, weights), posed_cam = thumbnail_camera(scene, rig, s_posed, weights);
    auto pixel = [&](const Camera& c, glm::vec3 p) {
        const glm::vec3 q = c.project(p, size, size);
        return glm::ivec2(int(q.x), int(q.y));
    };
    const glm::ivec2 rest_here = pixel(rest_cam, forearm(s_rest));
    const glm::ivec2 posed_here = pixel(posed_cam, forearm(s_posed)), posed_was = pixel(posed_cam, forearm(s_rest));
    ASSERT_GT(glm::length(glm::vec2(posed_here - posed_was)), 15.0f);
    EXPECT_GT(differs_from_background(rest.at(rest_here.x, rest_here.y)), 30) << "the forearm at rest";
    EXPECT_GT(differs_from_background(posed.at(posed_here.x, posed_here.y)), 30) << "the raised forearm";
    EXPECT_LT(differs_from_background(posed.at(posed_was.x, posed_was.y)), 12) << "skin left where the forearm was";
    EXPECT_THROW(render_pose_thumbnail(scene, rig, raised, SkinWeights{}), std::invalid_argument);
    glfwDestroyWindow(window);
}
