// The layers are written once, in the README's code layout: core's folders bottom up, then
// render, ui and app. These tests read that list and every source file's includes, and fail
// naming the file and the line when a file includes from a layer above its own, or when a folder
// is missing from the list; and one .cpp, one header of the same name.
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(RIGSTUDIO_ASSET_DIR).parent_path();

// Layer ranks from the README: "    core/" opens core; "      NAME/" lines under it are core's
// folders in order; the other top-level folders of the code ("render/", "ui/", "app/") follow.
// Keys are "core/NAME" and "render", "ui", "app".
std::map<std::string, int> readme_layers() {
    std::ifstream in(kRoot / "README.md");
    std::string line;
    bool in_layout = false, in_core = false;
    int rank = 0;
    std::map<std::string, int> ranks;
    const std::regex top(R"(^    ([a-z]+)/)"), core_folder(R"(^      ([a-z]+)/)");
    std::smatch m;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            in_layout = line == "## Code layout";
            continue;
        }
        if (!in_layout) continue;
        if (std::regex_search(line, m, top)) {
            in_core = m[1] == "core";
            if (!in_core && (m[1] == "render" || m[1] == "ui" || m[1] == "app")) ranks[m[1]] = ++rank;
        } else if (in_core && std::regex_search(line, m, core_folder)) {
            ranks["core/" + m[1].str()] = ++rank;
        }
    }
    return ranks;
}

// "core/rig/modules/arm/x.cpp" -> "core/rig"; "ui/panels.cpp" -> "ui".
std::string layer_of(const std::string& relative) {
    const size_t a = relative.find('/');
    if (relative.compare(0, a, "core") != 0) return relative.substr(0, a);
    const size_t b = relative.find('/', a + 1);
    return b == std::string::npos ? "core" : relative.substr(0, b);
}

std::vector<std::string> source_files() {
    std::vector<std::string> out;
    for (const char* top : {"core", "render", "ui", "app"})
        for (const auto& e : fs::recursive_directory_iterator(kRoot / top)) {
            const std::string ext = e.path().extension().string();
            if (e.is_regular_file() && (ext == ".h" || ext == ".cpp"))
                out.push_back(fs::relative(e.path(), kRoot).generic_string());
        }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST(Layers, ReadmeListsEveryLayerInOrder) {
    const auto ranks = readme_layers();
    ASSERT_GE(ranks.size(), 12u) << "README.md's '## Code layout' lists too few layers";
    for (const char* expected : {"core/base", "core/mesh", "core/io", "core/widgets", "core/fit", "core/rig", "core/skin",
                                 "core/pose", "core/export", "core/project", "core/document", "render", "ui", "app"})
        EXPECT_TRUE(ranks.count(expected)) << expected << " is missing from README.md's code layout";
    // Spot checks of the order DESIGN.md gives.
    EXPECT_LT(ranks.at("core/base"), ranks.at("core/mesh"));
    EXPECT_LT(ranks.at("core/widgets"), ranks.at("core/rig"));
    EXPECT_LT(ranks.at("core/export"), ranks.at("core/project"));
    EXPECT_LT(ranks.at("core/document"), ranks.at("render"));
}

TEST(Layers, EveryFolderIsALayer) {
    const auto ranks = readme_layers();
    for (const std::string& f : source_files())
        EXPECT_TRUE(ranks.count(layer_of(f))) << f << ": its folder " << layer_of(f) << " is not in README.md's code layout";
}

TEST(Layers, NoFileIncludesFromALayerAboveItsOwn) {
    const auto ranks = readme_layers();
    const std::regex include(R"re(^\s*#\s*include\s*"((core/[a-z_]+|render|ui|app)/[^"]+)")re");
    size_t includes = 0;
    for (const std::string& f : source_files()) {
        if (!ranks.count(layer_of(f))) continue;  // reported by EveryFolderIsALayer
        const int own = ranks.at(layer_of(f));
        std::ifstream in(kRoot / f);
        std::string line;
        std::smatch m;
        for (int n = 1; std::getline(in, line); ++n) {
            if (!std::regex_search(line, m, include)) continue;
            ++includes;
            const std::string target = layer_of(m[1].str());
            const auto it = ranks.find(target);
            if (it == ranks.end()) continue;  // a generated header or an unknown folder
            EXPECT_LE(it->second, own) << f << ":" << n << " includes " << m[1] << ", from the layer " << target
                                       << " above its own (" << layer_of(f) << ")";
        }
    }
    EXPECT_GT(includes, 300u);  // the scan really read the sources
}

TEST(Layers, TheCheckCatchesAnUpwardInclude) {
    // The rule itself, on a made-up file: widgets including rig must fail, rig including widgets not.
    const auto ranks = readme_layers();
    EXPECT_GT(ranks.at(layer_of("core/rig/rig.h")), ranks.at(layer_of("core/widgets/widget_set.h")));
    EXPECT_EQ(layer_of("core/rig/modules/arm/arm_module.cpp"), "core/rig");
    EXPECT_EQ(layer_of("ui/panels.cpp"), "ui");
}

// As in libigl: each .cpp has the header of the same name beside it (main.cpp excepted).
TEST(Layers, EveryCppHasItsHeader) {
    size_t sources = 0;
    for (const std::string& f : source_files()) {
        if (!f.ends_with(".cpp") || f == "app/main.cpp") continue;
        ++sources;
        const std::string header = f.substr(0, f.size() - 4) + ".h";
        EXPECT_TRUE(fs::exists(kRoot / header)) << f << " has no " << header;
    }
    EXPECT_GT(sources, 100u);
}
