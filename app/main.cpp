// rigstudio: the GUI by default, or a headless command (render, widgets, make-samples).
#include "app/args.h"
#include "app/command_build.h"
#include "app/command_export.h"
#include "app/command_gui.h"
#include "app/command_key.h"
#include "app/command_make_samples.h"
#include "app/command_pose.h"
#include "app/command_render.h"
#include "app/command_weights.h"
#include "app/command_widgets.h"
#include "core/base/process_tuning.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char* kUsage = R"(RigStudio - rig biped and quadruped characters in minutes.

Usage:
  rigstudio [FILE] [--template biped|quadruped] [--widgets WIDGETS.json] [--front AXIS] [--up AXIS]
            [--size WxH]
      Opens the app on a mesh (.glb .gltf .obj .ply .off .stl .fbx .dae .3ds .x .blend) or a
      project (.rig.json); with no FILE, on the bundled quadruped sample.
  rigstudio render FILE --out IMAGE.png [--size WxH] [--view front|side|top|persp] [--no-xray] [--rig]
                   [--heat JOINT] [--pose POSE.json] [--clip NAME --frame N | --frames A:B --out DIR]
                   [--explain CONTROL [--teach-off LIST]]
      Draws the scene off-screen (works under Xvfb) and writes a PNG; --rig draws the built
      rig's bones and controls instead of the widgets; --heat shows one joint's skin weights;
      --pose skins the mesh on the GPU into a pose file's pose; --clip with --frame draws
      that frame of an animation clip, with --frames A:B every frame into DIR/frame_NNNN.png;
      --explain draws the teaching overlay of one control in the project's pose (or --pose)
      and prints its explanation and numbers, --teach-off switching mechanisms off first
      (pole,stretch,twist,footroll,spline).
  rigstudio widgets FILE [--template biped|quadruped] --out WIDGETS.json
      Writes the placed widgets as JSON.
  rigstudio build FILE [--weights WEIGHTS.json] [--save PROJECT.rig.json] [--report REPORT.json]
                  [--out OUT.glb|OUT.fbx]
      Builds the skeleton and the control rig from the widgets (the guide checks go to stderr
      and into the report); --out exports the rigged character right after. --weights takes
      the skin weights from a file (the layout `rigstudio weights --out` writes, bones named
      as the rig's joints) as the project's painted weights.
  rigstudio export FILE --out OUT.glb|OUT.gltf|OUT.fbx [--weights WEIGHTS.json] [--pose POSE.json] [--rest]
                   [--poses-as-animations] [--clips all|NAME,...] [--bake-all] [--influences 4|8]
                   [--report REPORT.json]
      Builds the rig and the skin weights and writes a skinned glTF 2.0: the mesh, the deform
      skeleton in the project's pose (or --pose, or --rest), with the project's painted
      weights (or --weights) over the automatic ones, saved poses as one-key animations,
      the project's animation clips (--clips) baked at their fps as named animations (a joint
      one control drives keeps that control's keys; --bake-all bakes every joint every frame),
      and the project in the file's extras (rigstudio FILE.glb reopens it); OUT.fbx writes a
      binary FBX 7.4 with the same skeleton, weights, pose, clips and takes. Prints what travels,
      what stays in RigStudio, and anything an engine would mishandle.
  rigstudio pose FILE --pose POSE.json [--mirror] [--blend PERCENT] [--add-to-library NAME]
                 --out POSED.rig.json
      Applies a pose file to a project (or a mesh) and saves it as the project's current pose:
      --mirror puts it on the other side, --blend goes PERCENT of the way from the current
      pose, --add-to-library also keeps it in the pose library (with a thumbnail when there is
      a display).
  rigstudio key FILE --clip NAME [--fps 24|30|60] --frame N --pose POSE.json [--frame M --pose P2.json ...]
                [--interpolation smooth|linear|stepped] --out OUT.rig.json
      Sets animation keys from pose files: each pose file's controls are keyed on its frame of
      the clip (made when the project lacks it); the other controls keep their keys or rest.
  rigstudio weights MESH --skeleton SKELETON.json --out WEIGHTS.json [--influences 4|8] [--report R.json]
      Automatic skin weights (bone heat) for a skeleton made anywhere (progress on stderr).
  rigstudio make-samples --out DIR
      Regenerates the bundled sample characters (biped.glb, quadruped.glb).

Options for every command that opens a mesh:
  --template NAME      widget template (default: guessed from the mesh's proportions)
  --widgets FILE       take widget positions from a widgets JSON file
  --front AXIS         the character's front in the file: +Z (default), -Z, +X, -X, +Y, -Y
  --up AXIS            the file's up axis: +Y (default) or +Z

  --help, --version    this text; the version
Exit status: 0 success, 1 bad input, 2 bad usage.
)";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (!args.empty() && args[0] == "--version") {
        std::printf("rigstudio %s\n", RIGSTUDIO_VERSION);
        return 0;
    }
    rs::restart_tuned(argv);  // only for the commands that compute or draw
    try {
        const std::string command = args.empty() ? "" : args[0];
        const std::vector<std::string> rest(args.begin() + (args.empty() ? 0 : 1), args.end());
        if (command == "render") return rs::command_render(rest);
        if (command == "widgets") return rs::command_widgets(rest);
        if (command == "build") return rs::command_build(rest);
        if (command == "export") return rs::command_export(rest);
        if (command == "pose") return rs::command_pose(rest);
        if (command == "key") return rs::command_key(rest);
        if (command == "weights") return rs::command_weights(rest);
        if (command == "make-samples") return rs::command_make_samples_cli(rest);
        return rs::command_gui(args);
    } catch (const rs::UsageError& e) {
        std::fprintf(stderr, "rigstudio: %s (see rigstudio --help)\n", e.what());
        return 2;
    }
}
