// rigstudio key (see command_key.h).
#include "app/command_key.h"

#include "app/command_common.h"
#include "core/anim/key_ops.h"
#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {
namespace {

struct FrameKey {
    int frame = 0;
    std::string pose;  // the pose file
};

// Takes the ordered --frame N --pose FILE pairs out of argv (parse_args keeps one value per
// option); every --frame must be followed by its --pose.
std::vector<FrameKey> take_frame_keys(std::vector<std::string>& argv) {
    std::vector<FrameKey> keys;
    std::vector<std::string> rest;
    for (size_t i = 0; i < argv.size(); ++i) {
        if (argv[i] == "--pose") throw UsageError("--pose must follow its --frame N");
        if (argv[i] != "--frame") {
            rest.push_back(argv[i]);
            continue;
        }
        if (i + 3 >= argv.size() || argv[i + 2] != "--pose") throw UsageError("--frame needs N then --pose POSE.json");
        const std::string& text = argv[i + 1];
        size_t used = 0;
        int frame = 0;
        try {
            frame = std::stoi(text, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != text.size() || std::abs(frame) > 100000)
            throw UsageError("--frame must be a whole frame number, got '" + text + "'");
        keys.push_back({frame, argv[i + 3]});
        i += 3;
    }
    argv = std::move(rest);
    return keys;
}

Clip& clip_named(Project& project, const std::string& name) {
    for (Clip& c : project.clips)
        if (c.name == name) return c;
    Clip c;
    c.name = name;
    project.clips.push_back(c);
    return project.clips.back();
}

}  // namespace

int command_key(const std::vector<std::string>& argv_in) {
    std::vector<std::string> argv = argv_in;
    const std::vector<FrameKey> keys = take_frame_keys(argv);
    const Args args = parse_args(argv, with_open_options({"--clip", "--fps", "--interpolation", "--out"}), {"--no-fit"});
    if (args.positional.size() != 1) throw UsageError("key needs one PROJECT (or a mesh)");
    if (!args.has("--clip") || args.get("--clip").empty()) throw UsageError("key needs --clip NAME");
    if (keys.empty()) throw UsageError("key needs at least one --frame N --pose POSE.json");
    if (!args.has("--out")) throw UsageError("key needs --out OUT.rig.json");
    Interpolation interp = Interpolation::Smooth;
    if (args.has("--interpolation") && !interpolation_from_name(args.get("--interpolation"), interp))
        throw UsageError("--interpolation must be smooth, linear or stepped");
    int fps = 0;
    if (args.has("--fps")) {
        const std::string f = args.get("--fps");
        fps = f == "24" ? 24 : f == "30" ? 30 : f == "60" ? 60 : 0;
        if (!fps) throw UsageError("--fps must be 24, 30 or 60");
    }
    const std::string& file = args.positional[0];
    return run_reporting_errors(file, [&] {
        Scene scene = open_scene(file, open_options_from(args));
        const Rig rig = build_scene_rig(scene).result.rig;
        const bool existed = std::any_of(scene.project.clips.begin(), scene.project.clips.end(),
                                         [&](const Clip& c) { return c.name == args.get("--clip"); });
        Clip& clip = clip_named(scene.project, args.get("--clip"));
        if (fps) clip.fps = fps;
        size_t keyed = 0;
        for (const FrameKey& k : keys) {
            const NamedPose named = named_pose_from_json(parse_json(read_text_file(k.pose), k.pose), k.pose);
            const RigPose pose = resolve_pose(rig, named, k.pose);
            std::vector<int> controls;
            for (const auto& [name, c] : named.controls) controls.push_back(rig.find_control(name));
            set_keys(rig, clip, pose, float(k.frame), controls, interp);
            keyed += controls.size();
        }
        const auto [lo, hi] = std::minmax_element(keys.begin(), keys.end(), [](const FrameKey& a, const FrameKey& b) { return a.frame < b.frame; });
        clip.start = existed ? std::min(clip.start, lo->frame) : lo->frame;
        clip.end = existed ? std::max(clip.end, hi->frame) : hi->frame;
        save_project(scene.project, args.get("--out"));
        std::printf("keyed %zu control(s) on %zu frame(s) of clip '%s' (%d fps, frames %d to %d, %s): wrote %s\n", keyed,
                    keys.size(), clip.name.c_str(), clip.fps, clip.start, clip.end, interpolation_name(interp),
                    args.get("--out").c_str());
    });
}

}  // namespace rs
