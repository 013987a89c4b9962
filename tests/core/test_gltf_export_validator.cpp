// The Khronos glTF-Validator finds no error and no warning in exports of the bundled samples
// and of every character in ../shared/assets (rigged with the template its shape gets).
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "core/pose/named_pose.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

using namespace rs;

namespace {

// Opens, builds, binds with `influences` and exports to DIR/NAME.EXT; returns the file.
std::string export_character(const std::string& mesh, const OpenOptions& open, const ExportOptions& options,
                             const std::string& ext = ".glb") {
    Scene scene = open_scene(mesh, open);
    const Rig rig = build_scene_rig(scene).result.rig;
    RigPose pose = rest_pose(rig);
    for (size_t c = 0; c < pose.channels.size(); ++c) pose.channels[c].rotate = {5.0f, -7.0f, 9.0f};  // every control moved
    // Two library poses, so clips are exercised wherever asked for.
    RigPose bend = rest_pose(rig);
    for (auto& ch : bend.channels) ch.rotate = {-12.0f, 8.0f, 20.0f};
    scene.project.library = {{"bend", capture_pose(rig, bend), ""}, {"rest", {}, ""}};
    WeightOptions w;
    w.max_influences = options.influences;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton, w);
    const std::string out = test::temp_dir() + "/export" + ext;
    const ExportReport report = export_scene(scene, rig, pose, weights, options, out);
    EXPECT_GT(report.bytes, 0u);
    return out;
}

}  // namespace

TEST(GltfExportValidator, BundledSamplesAreCleanInEveryVariant) {
    for (const char* sample : {"biped", "quadruped"}) {
        SCOPED_TRACE(sample);
        RS_EXPECT_VALID_GLTF(export_character(bundled_sample(sample), {}, {}));
        ExportOptions all;  // 8 influences, the library as clips, a .gltf with its buffer as a data URI
        all.influences = 8;
        all.poses_as_animations = true;
        RS_EXPECT_VALID_GLTF(export_character(bundled_sample(sample), {}, all, ".gltf"));
        ExportOptions rest;
        rest.rest = true;
        RS_EXPECT_VALID_GLTF(export_character(bundled_sample(sample), {}, rest));
    }
}

TEST(GltfExportValidator, EverySharedCharacterIsClean) {
    RS_REQUIRE_SHARED_ASSET(probe, "Fox.glb");
    const auto characters = test::shared_characters();
    EXPECT_EQ(characters.size(), 16u);  // ../shared/assets/README.md lists 16 characters
    for (const test::SharedCharacter& c : characters) {
        SCOPED_TRACE(c.name);
        OpenOptions open;
        open.axes = Axes{c.front, "+Y"};
        ExportOptions options;
        options.poses_as_animations = true;
        const std::string file = export_character(c.path, open, options);
        RS_EXPECT_VALID_GLTF(file);
        // Textures and materials of glTF inputs travel.
        const Mesh in = load_mesh(c.path, *open.axes), out = load_mesh(file);
        EXPECT_EQ(out.textures.size(), in.textures.size());
        EXPECT_EQ(out.materials.size(), in.materials.size());
        for (size_t t = 0; t < in.textures.size() && t < out.textures.size(); ++t) EXPECT_EQ(out.textures[t].encoded, in.textures[t].encoded);
        EXPECT_EQ(out.positions.size(), in.positions.size());
    }
}
