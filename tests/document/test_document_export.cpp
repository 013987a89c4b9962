// File > Export glTF's logic with no display: the plan says why it cannot export yet, the
// export binds the weights itself when the background ones are not ready, writes the current
// pose, reports to the status bar, and a failure writes nothing.
#include "core/document/document_export.h"
#include "core/io/gltf_load.h"
#include "support/test_support.h"

#include <chrono>
#include <filesystem>
#include <thread>

namespace fs = std::filesystem;
using namespace rs;

TEST(DocumentExport, PlansAndExportsTheDocumentsRigInItsPose) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("quadruped"))) << d.status();
    ExportChoices choices;
    choices.path = test::temp_dir() + "/q.glb";
    EXPECT_EQ(fs::path(default_export_path(d)).filename(), "quadruped_rigged.glb");
    std::string why;
    EXPECT_FALSE(plan_document_export(d, choices, &why));
    EXPECT_NE(why.find("Build the rig first"), std::string::npos) << why;
    EXPECT_FALSE(export_document(d, choices));
    EXPECT_TRUE(d.status_is_error());
    EXPECT_FALSE(fs::exists(choices.path));

    ASSERT_TRUE(d.build_rig());
    d.cancel_weights();  // not ready: the export binds them itself
    RigPose turned = d.pose();
    turned.channels[d.rig()->find_control("C_head_ctrl")].rotate = {0.0f, 35.0f, 0.0f};
    d.edit_pose(turned);
    const auto report = export_document(d, choices);
    ASSERT_TRUE(report) << d.status();
    EXPECT_FALSE(d.status_is_error());
    EXPECT_NE(d.status().find("exported " + choices.path), std::string::npos) << d.status();
    EXPECT_EQ(report->joints, read_gltf_skin(choices.path).names.size());
    // The head's node carries the pose.
    EXPECT_EQ(open_scene(choices.path).project.pose.controls.at("C_head_ctrl").rotate, glm::vec3(0.0f, 35.0f, 0.0f));

    // With the background weights ready, the plan is the report.
    d.start_weights();
    for (int i = 0; i < 6000 && d.weights_job(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(d.weights().has_value()) << d.status();
    const auto plan = plan_document_export(d, choices, &why);
    ASSERT_TRUE(plan) << why;
    EXPECT_EQ(plan->vertices, d.scene().mesh.vertex_count());

    // Moved widgets: the built rig no longer matches them, so it asks for a rebuild.
    glm::vec3 p = d.widgets().widgets[0].position;
    p.y += 0.05f;
    d.set_widget_position(0, p);
    EXPECT_FALSE(plan_document_export(d, choices, &why));
    EXPECT_NE(why.find("build the rig again"), std::string::npos) << why;
}

TEST(DocumentExport, AFailedExportWritesNothingAndSaysWhy) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("biped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    ExportChoices choices;
    choices.path = test::temp_dir() + "/missing/dir/b.glb";
    EXPECT_FALSE(export_document(d, choices));
    EXPECT_TRUE(d.status_is_error());
    EXPECT_NE(d.status().find(choices.path), std::string::npos) << d.status();
    EXPECT_FALSE(fs::exists(fs::path(choices.path).parent_path()));
}
