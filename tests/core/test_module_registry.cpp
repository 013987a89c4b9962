// The module registry: every folder of core/rig/modules with a registration file is a
// registered type (found by scanning, not by a list), the traits say what the old type-name
// lists said, unknown types build as FK chains, and every module's build keeps to the step
// kinds its type declares.
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/module_registry.h"
#include "support/test_support.h"

#include <filesystem>
#include <set>

using namespace rs;
namespace fs = std::filesystem;

TEST(ModuleRegistry, EveryModuleFolderIsRegistered) {
    const fs::path modules = fs::path(RIGSTUDIO_ASSET_DIR).parent_path() / "core/rig/modules";
    std::set<std::string> folders, registered;
    for (const auto& e : fs::directory_iterator(modules))
        if (e.is_directory() && fs::exists(e.path() / (e.path().filename().string() + "_module.cpp")))
            folders.insert(e.path().filename().string());
    for (const ModuleType& t : module_registry().types()) {
        registered.insert(t.name);
        EXPECT_NE(t.build, nullptr) << t.name;
    }
    EXPECT_EQ(folders, registered);
    for (const char* name : {"root", "chain", "spine", "neck", "arm", "leg", "frontLeg", "hindLeg", "hand", "finger", "tail"})
        EXPECT_TRUE(registered.count(name)) << name;
    EXPECT_FALSE(registered.count("limb"));    // the shared base limb is no type of its own
    EXPECT_FALSE(registered.count("spline"));  // nor the spine's and neck's spline mechanism
}

TEST(ModuleRegistry, UnknownTypesAreChains) {
    EXPECT_EQ(find_module_type("ear").name, "chain");
    EXPECT_EQ(find_module_type("").name, "chain");
    EXPECT_EQ(find_module_type("arm").name, "arm");
}

// The traits carry what skeleton.cpp, guide_checks.cpp and the picker hard-coded per type.
TEST(ModuleRegistry, TraitsAreTheOldTypeLists) {
    const std::set<std::string> limb_like{"arm", "leg", "frontLeg", "hindLeg", "finger", "hand"};
    const std::set<std::string> with_ik{"arm", "leg", "frontLeg", "hindLeg"};
    for (const ModuleType& t : module_registry().types()) {
        SCOPED_TRACE(t.name);
        EXPECT_EQ(t.traits.limb_like, limb_like.count(t.name) == 1);
        EXPECT_EQ(t.traits.has_ik, with_ik.count(t.name) == 1);
        EXPECT_EQ(t.traits.curls_as_whole, t.name == "hand" || t.name == "finger");
        EXPECT_EQ(t.traits.removable, t.name != "root");
        EXPECT_EQ(t.traits.picker_side_view, t.name == "hindLeg");
        EXPECT_EQ(t.traits.picker == PickerPlacement::HandInset, t.name == "hand");
    }
    EXPECT_EQ(find_module_type("arm").traits.pole_direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(find_module_type("frontLeg").traits.pole_direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(find_module_type("leg").traits.pole_direction, glm::vec3(0, 0, 1));
    EXPECT_EQ(find_module_type("hindLeg").traits.pole_direction, glm::vec3(0, 0, 1));
    EXPECT_EQ(find_module_type("hand").traits.pole_direction, glm::vec3(0, 1, 0));
    EXPECT_EQ(find_module_type("finger").traits.pole_direction, glm::vec3(0, 1, 0));
    EXPECT_EQ(find_module_type("ear").traits.pole_direction, glm::vec3(0, 0, 1));
    EXPECT_EQ(find_module_type("arm").traits.hinge_index, 2);
    EXPECT_EQ(find_module_type("frontLeg").traits.hinge_index, 2);
    EXPECT_EQ(find_module_type("leg").traits.hinge_index, 1);
    EXPECT_EQ(find_module_type("hindLeg").traits.hinge_index, 1);
    EXPECT_EQ(find_module_type("hand").traits.hinge_index, -1);
    EXPECT_EQ(find_module_type("spine").traits.hinge_index, -1);
}

// Each sample's modules: the build of each emits only the step kinds its type declares, the
// IK trait matches what was built, and the types come from the template, not the names.
TEST(ModuleRegistry, BuildsKeepToTheirDeclaredStepKinds) {
    for (const char* sample : {"biped", "quadruped"}) {
        SCOPED_TRACE(sample);
        const Scene scene = open_scene(bundled_sample(sample));
        const Rig rig = build_scene_rig(scene, {}).result.rig;
        int covered = 0;
        for (const RigModule& m : rig.modules) {
            SCOPED_TRACE(m.name);
            const ModuleType& type = find_module_type(m.type);
            EXPECT_EQ(m.has_ik(), type.traits.has_ik);
            ASSERT_LE(size_t(m.first_step + m.step_count), rig.steps.size());
            EXPECT_GT(m.step_count, 0);
            for (int s = m.first_step; s < m.first_step + m.step_count; ++s)
                EXPECT_NE(step_bit(rig.steps[size_t(s)]) & type.traits.step_kinds, 0u) << "step " << s << " kind " << rig.steps[size_t(s)].index();
            covered += m.step_count;
        }
        EXPECT_EQ(size_t(covered), rig.steps.size());  // every step belongs to a module
        const int ear = rig.find_control("L_ear1_ctrl");
        if (std::string(sample) == "quadruped") {
            ASSERT_GE(ear, 0);
            EXPECT_EQ(rig.modules[0].type, "root");
        }
    }
}
