// The widget-fitting editor: the open scene, the selection, the camera and undo, and every
// command the panels, keys and mouse issue. No ImGui here: panels call these.
#pragma once
#include "core/pose/pick_walk.h"
#include "core/project/scene.h"
#include "core/rig/guide_checks.h"
#include "core/rig/rig.h"
#include "core/skin/skin_weights.h"

#include <atomic>
#include <memory>
#include <thread>
#include "render/camera.h"
#include "ui/undo_stack.h"

#include <optional>
#include <string>

namespace rs {

enum class SelectMode { Replace, Add, Toggle };  // click, Shift+click, Ctrl+click

class Editor {
public:
    Scene scene;
    Camera camera;
    int selected = -1;
    bool dirty = false;
    bool mesh_changed = true;  // the renderer must upload the mesh again
    std::string status;        // last message for the status bar
    bool status_is_error = false;
    std::vector<std::string> messages;  // every report since the app last printed them

    // The built rig (after Build Rig) and its pose; the widgets stay the source of truth.
    std::optional<Rig> rig;
    RigPose pose;
    RigState rig_state;
    bool rig_mode = false;           // showing the rig (true) or the widgets (false)
    std::vector<GuideIssue> checks;  // live guide checks of the current widgets

    // Skin weights, computed off the UI thread after each build; the window keeps drawing.
    struct WeightsJob {
        std::thread thread;
        std::atomic<float> progress{0.0f};
        std::atomic<bool> cancel{false}, done{false};
        SkinWeights result;
        WeightReport report;
        std::string error;
        ~WeightsJob();
    };
    std::unique_ptr<WeightsJob> weights_job;
    std::optional<SkinWeights> weights;  // for the rig's skeleton joints (bone index = joint)
    bool weights_changed = false;        // the renderer must upload them
    int selected_control = -1;           // in rig mode: the active (last selected) control
    std::vector<int> control_selection;  // every selected control; the active one last
    PickWalkTable pick_walk_table;       // per built rig
    int rig_generation = 0;              // counts builds: panels cache per-rig layouts by it
    int heat_joint = -1;                 // joint whose weights are shown as a heat map
    bool heat_changed = false;
    std::vector<glm::mat4> skin_matrices;  // per joint, this frame
    std::vector<glm::mat4> inverse_bind;   // per joint, set once per build
    bool dual_quaternion = false;          // skin with DQS on the CPU instead of LBS on the GPU
    std::vector<glm::vec3> skinned_positions, skinned_normals;  // the CPU-skinned mesh (DQS)
    bool vertices_changed = false;         // the renderer must upload the CPU-skinned mesh

    bool build_rig();                // from the current widgets; shows the rig
    void edit_widgets();             // back to the widgets, positions kept
    void update_checks();            // after widgets moved (cheap: the mesh context is kept)
    void start_weights();            // (re)computes the weights in the background
    void cancel_weights();
    void poll_weights();             // once a frame: takes finished results
    void pose_changed();             // re-evaluates the rig and the skinning matrices
    std::vector<float> heat_of(int joint) const;  // per vertex, the joint's weight

    // Opens a mesh or project; on failure keeps the current scene and reports the error.
    bool open(const std::string& path, const OpenOptions& options = {});
    bool save();                              // to scene.project_path; false if it has none
    bool save_as(const std::string& path);
    std::string suggested_save_path() const;  // next to the mesh, MESH_STEM.rig.json
    void autosave();                          // to autosave_path() when there are unsaved edits
    static std::string autosave_path();

    // A drag is one undo step however many moves it makes.
    void begin_edit();
    void move_widget(int index, const glm::vec3& position);  // mirrored as the options say
    void end_edit();
    void set_widget_position(int index, const glm::vec3& position);  // one step

    void mirror_now(Side from);
    void set_mirror(bool enabled);
    void add_part(const std::string& part_template, const std::string& parent, const std::string& tag);
    void undo();  // the pose in rig mode, the widgets otherwise
    void redo();

    // ---- posing (editor_pose.cpp) ----
    void select_control(int control, SelectMode mode = SelectMode::Replace);  // -1 with Replace clears
    void walk(WalkDirection direction);  // pick-walk from the active control (arrow keys)
    // A drag or a field edit is one undo step however many changes it makes.
    void begin_pose_edit();
    void end_pose_edit();
    void set_pose(const RigPose& next, const std::string& what);  // one step, reported
    void reset_selected_controls();
    void reset_all_controls();
    bool switch_ikfk();           // the active control's limb to the other mode, matched
    void mirror_current_pose();
    // Blends the library pose in by `weight` (0..1), mirrored if asked; with `selected_only`
    // only the selected controls take it (a hand pose on one hand).
    void apply_library_pose(int index, bool mirrored, float weight, bool selected_only = false);
    void add_library_pose(const std::string& name, std::string thumbnail_png);
    void delete_library_pose(int index);
    bool import_poses(const std::string& path);  // a pose file, or another character's project (transferred)
    bool export_pose(const std::string& path);   // the current pose as a pose file
    const RigModule* active_limb() const;        // the limb module of the active control, if any

    void frame_all();
    void frame_selected();
    void set_view(View view);

private:
    void report(const std::string& message, bool error = false);
    void capture_project_pose();                 // the current pose into the project, by name
    RigPose pose_from_names(const NamedPose& named);  // what of it the rig has (skipped names reported)
    UndoStack history_;
    PoseHistory pose_history_;
    std::optional<RigPose> pose_edit_start_;
    std::optional<GuideContext> guide_context_;  // per mesh
    WidgetSet defaults_;                         // the template as placed: its bend directions
    bool checks_dirty_ = true;
    std::optional<WidgetSet> edit_start_;
    bool autosaved_ = true;
};

}  // namespace rs
