// Save As and Export start in the project's folder, or home when it is not writable (issue
// #17, item 6): a mesh opened from a folder that is gone or read-only offers $HOME.
#include "core/document/document.h"
#include "core/document/document_export.h"
#include "core/document/start_folder.h"
#include "support/test_support.h"

#include <filesystem>
#include <unistd.h>

using namespace rs;
namespace fs = std::filesystem;

TEST(StartFolder, TheMeshFolderWhenWritableElseHome) {
    const std::string dir = test::temp_dir();
    const std::string home = dir + "/home";
    fs::create_directories(home);
    const char* old_home = std::getenv("HOME");
    const std::string saved_home = old_home ? old_home : "";
    setenv("HOME", home.c_str(), 1);

    const std::string folder = dir + "/meshes";
    fs::create_directories(folder);
    fs::copy_file(bundled_sample("biped"), folder + "/hero.glb");
    Document d;
    ASSERT_TRUE(d.open(folder + "/hero.glb")) << d.status();
    EXPECT_EQ(d.suggested_save_path(), folder + "/hero.rig.json");
    EXPECT_EQ(default_export_path(d), folder + "/hero_rigged.glb");
    ASSERT_TRUE(d.save_as(folder + "/hero.rig.json"));
    EXPECT_EQ(d.suggested_save_path(), folder + "/hero.rig.json");

    // The folder goes away (an unmounted share): both start at home.
    fs::remove_all(folder);
    EXPECT_FALSE(folder_writable(folder));
    EXPECT_EQ(d.suggested_save_path(), home + "/hero.rig.json");
    EXPECT_EQ(default_export_path(d), home + "/hero_rigged.glb");

    // A read-only folder (root may write anywhere, so only checked for other users).
    if (geteuid() != 0) {
        const std::string ro = dir + "/readonly";
        fs::create_directories(ro);
        fs::copy_file(bundled_sample("biped"), ro + "/hero.glb");
        fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
        Document r;
        ASSERT_TRUE(r.open(ro + "/hero.glb")) << r.status();
        EXPECT_EQ(r.suggested_save_path(), home + "/hero.rig.json");
        fs::permissions(ro, fs::perms::owner_all);
    }
    if (old_home) setenv("HOME", saved_home.c_str(), 1);
    else unsetenv("HOME");
}
