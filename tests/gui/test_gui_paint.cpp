// A user painting weights (real X input from xdotool under Xvfb): build the rig, P for Paint
// Weights, Shift+click the chest to pick the joint with most weight there, drag a stroke
// across it, save; undo, save again; reopen the first save and save it again. The saved
// projects are checked against the automatic weights computed here: the stroke's vertices
// gained weight for the joint, nothing outside the brush's reach changed, the undo gave back
// the automatic weights exactly, and the reopened project kept every painted value.
#include "core/project/painted_weights.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/project/scene_weights.h"
#include "core/skin/paint_pick.h"
#include "core/skin/rig_binding.h"
#include "render/camera.h"
#include "support/gui_session.h"
#include "support/test_support.h"

#include <algorithm>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 800;
constexpr float kRadiusPixels = 40.0f;  // PaintMode's default brush

float weight(const SkinWeights& w, size_t v, int joint) {
    for (int s = 0; s < w.slots; ++s)
        if (w.bones[v * size_t(w.slots) + size_t(s)] == joint) return w.weights[v * size_t(w.slots) + size_t(s)];
    return 0.0f;
}

}  // namespace

TEST(GuiPaint, PickAJointPaintAStrokeUndoSaveAndReopen) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb"), project = dir + "/hero.rig.json", painted_copy = dir + "/painted.rig.json";

    // Where the stroke goes: across the front of the chest's left side, in the app's first view.
    const Scene scene = open_scene(mesh);
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(scene.bounds);
    const Bounds& b = scene.bounds;
    const Ray front{glm::vec3(0.07f, b.min.y + 0.68f * b.size().y, b.max.z + 1.0f), glm::vec3(0.0f, 0.0f, -1.0f)};
    const auto chest_hit = pick_surface(scene.mesh.positions, scene.mesh.indices, front);
    ASSERT_TRUE(chest_hit.has_value());
    const glm::vec3 at = camera.project(chest_hit->point, kW, test::kRigViewHeight);
    const glm::vec2 from(at.x - 30.0f, at.y), to(at.x + 30.0f, at.y);
    // The cursor's path on the surface (the pose is rest), and the brush's radius there.
    std::vector<glm::vec3> path;
    for (int i = 0; i <= 12; ++i) {
        const glm::vec2 c = from + (to - from) * (float(i) / 12.0f);
        const auto h = pick_surface(scene.mesh.positions, scene.mesh.indices, camera.pixel_ray(c.x, c.y, kW, test::kRigViewHeight));
        ASSERT_TRUE(h.has_value()) << "the stroke leaves the mesh at cursor step " << i;
        path.push_back(h->point);
    }
    const float reach = kRadiusPixels * camera.pixel_size_at(chest_hit->point, test::kRigViewHeight);

    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value());
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    s.move({kW / 2.0f, 300.0f});
    s.press("p");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Paint Weights:").has_value());
    s.click(glm::vec2(at.x, at.y), "shift");
    const auto picked = s.app.seen_or_wait("rigstudio: Painting the weights of ");
    ASSERT_TRUE(picked.has_value()) << "Shift+click did not pick a joint";
    const std::string joint_name = picked->substr(std::string("rigstudio: Painting the weights of ").size());

    s.drag(from, to, 12);
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Paint stroke: ").has_value());

    s.move({kW / 2.0f, 60.0f});
    s.press("ctrl+s");  // Save As offers hero.rig.json; Enter accepts
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + project).has_value());
    fs::copy_file(project, painted_copy);
    s.press("ctrl+z");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Undo: Paint stroke").has_value());
    s.press("ctrl+s");
    // The second "Saved" line (pressing the keys reads the app's lines while it waits for frames).
    auto saves = [&] {
        return std::count(s.app.lines().begin(), s.app.lines().end(), "rigstudio: Saved " + project);
    };
    for (int i = 0; i < 300 && saves() < 2; ++i) s.app.next_line(0.1);
    ASSERT_EQ(saves(), 2);
    s.quit();

    // The painted save against the automatic weights of the same rig.
    const Project painted = load_project(painted_copy);
    ASSERT_TRUE(painted.painted.has_value());
    EXPECT_FALSE(painted.painted->whole);
    const Scene painted_scene = open_scene(painted_copy);
    const Rig rig = build_scene_rig(painted_scene).result.rig;
    const int joint = rig.skeleton.find(joint_name);
    ASSERT_GE(joint, 0) << joint_name;
    const SkinWeights automatic = bind_skin(painted_scene.mesh, rig.skeleton);
    std::vector<std::string> notes;
    const SkinWeights w = apply_painted_weights(*painted.painted, joint_names(rig.skeleton), automatic, &notes);
    EXPECT_TRUE(notes.empty());
    size_t gained = 0, changed = 0, far_changed = 0;
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        bool same = true;
        for (int k = 0; k < w.slots; ++k)
            same &= w.weights[v * 4 + size_t(k)] == automatic.weights[v * 4 + size_t(k)] && w.bones[v * 4 + size_t(k)] == automatic.bones[v * 4 + size_t(k)];
        if (same) continue;
        ++changed;
        gained += weight(w, v, joint) > weight(automatic, v, joint);
        float nearest = 1e9f;  // to the cursor's path (dabs are a few pixels apart along it)
        for (const glm::vec3& c : path) nearest = std::min(nearest, glm::length(painted_scene.mesh.positions[v] - c));
        if (nearest > 1.2f * reach) ++far_changed;
    }
    EXPECT_GT(changed, 30u);
    EXPECT_EQ(gained, changed) << "every changed vertex gained weight for " << joint_name;
    EXPECT_EQ(far_changed, 0u);

    // After the undo: no painted weights left (the weights equal the automatic ones exactly).
    EXPECT_FALSE(load_project(project).painted.has_value());

    // Reopened: the painted weights come back over the new automatic ones, and saving again
    // stores the same record.
    test::GuiSession again(painted_copy, dir);
    ASSERT_TRUE(again.start());
    again.press("b");
    ASSERT_TRUE(again.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    again.move({kW / 2.0f, 60.0f});
    again.press("ctrl+s");
    ASSERT_TRUE(again.app.seen_or_wait("rigstudio: Saved " + painted_copy).has_value());
    again.quit();
    const Project reopened = load_project(painted_copy);
    ASSERT_TRUE(reopened.painted.has_value());
    EXPECT_EQ(reopened.painted->vertices, painted.painted->vertices);
    EXPECT_EQ(reopened.painted->weights, painted.painted->weights);
}
