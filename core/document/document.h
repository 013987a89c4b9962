// What the editor edits, with no display: the open scene (project, mesh, widgets), the guide
// checks, the built rig with its pose, evaluated state and control selection, the skin weights
// and their background job, and the undo history of the widgets and of the pose. Every command
// the app's panels, keys and mouse issue is a method here, so a test can do all of it.
//
// Views never get a "changed" flag to clear: each piece of derived data has a revision counter
// that grows when it changes, and a view (the renderer's GPU buffers, the picker's layout, the
// export window's plan) redoes its work when a revision differs from the one it last used.
#pragma once
#include "core/document/document_anim.h"
#include "core/document/document_paint.h"
#include "core/document/undo_stack.h"
#include "core/pose/pick_walk.h"
#include "core/project/scene.h"
#include "core/rig/guide_checks.h"
#include "core/rig/rig.h"
#include "core/skin/weights_job.h"
#include "core/teach/teach_switches.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rs {

enum class SelectMode { Replace, Add, Toggle };  // click, Shift+click, Ctrl+click

struct Revisions {
    uint64_t mesh = 0;     // the scene's mesh (each open)
    uint64_t weights = 0;  // the skin weights (arrived or dropped)
    uint64_t pose = 0;     // the evaluated pose: rig state and skinning matrices
    uint64_t skinned = 0;  // the CPU-skinned vertices (dual quaternions, or the rest mesh)
    uint64_t heat = 0;     // the heat map shown (its joint, the mode, the weights)
    uint64_t rig = 0;      // the built rig (each build)
    uint64_t animation = 0;  // how other frames look: keys, the clip, the rig, the pose under the keys (not a frame change)
};

class Document {
public:
    Document() = default;
    Document(const Document&) = delete;
    Document& operator=(const Document&) = delete;

    // ---- the scene and its files ----
    // Opens a mesh or project; on failure keeps the current scene and reports the error. A
    // project saved while posing reopens posed (the rig is rebuilt and given its pose).
    bool open(const std::string& path, const OpenOptions& options = {});
    // Turns the character by quarter turns about up, to its left (turn_scene): for a mesh whose
    // facing was read wrongly. The widgets are placed and fitted again, the rig and weights go,
    // and the widgets' undo history is cleared (its positions were for the other facing).
    bool turn_character(int quarter_turns);
    // Reads the mesh with other axes (reread_scene): for a mesh from a file with no up axis of
    // its own (OBJ, PLY, OFF, STL) whose up was read wrongly; the facing is found again from
    // the shape, and the template chosen, placed and fitted again, as turn_character does.
    bool reread_character(const Axes& axes);
    bool save();                              // to the project path; false if it has none
    bool save_as(const std::string& path);    // ".rig.json" is added when missing
    std::string suggested_save_path() const;  // the project, or MESH_STEM.rig.json, in start_folder()
    void autosave();                          // to autosave_path() when there are unsaved edits
    static std::string autosave_path();       // $XDG_STATE_HOME/rigstudio/autosave.rig.json

    const Scene& scene() const { return scene_; }
    const WidgetSet& widgets() const { return scene_.project.widgets; }
    bool dirty() const { return dirty_; }

    // ---- widgets (a drag is one undo step however many moves it makes) ----
    void begin_edit();
    void move_widget(int index, const glm::vec3& position);  // mirrored as the options say; locks it (and its partner)
    void end_edit();
    void set_widget_position(int index, const glm::vec3& position);  // one step
    void mirror_now(Side from);
    void set_mirror(bool enabled);
    void set_centre_on_plane(bool keep);
    void add_part(const std::string& part_template, const std::string& parent, const std::string& tag);
    // Group edits (core/widgets/widget_groups.h). move_widgets, between begin_edit and end_edit,
    // sets each widget of `moving` to its position at begin_edit plus `delta` (one undo step per
    // drag). remove_widgets deletes the selected widgets with everything below them (and the
    // partners' with mirroring on) as one undo step; Add part brings a part back.
    void move_widgets(const std::vector<int>& moving, const glm::vec3& delta);
    void transform_widgets(const std::vector<int>& moving, const glm::mat4& transform);  // likewise, from begin_edit
    void cancel_edit();  // back to the widgets at begin_edit, no undo step
    void remove_widgets(const std::vector<int>& selected);
    void set_xray(bool xray);                // a project option
    void update_checks();                    // after widgets moved (cheap: the mesh context is kept)
    const std::vector<GuideIssue>& checks() const { return checks_; }
    // Replaces every widget at once as one undo step (Auto-fit, Fit chain, Markers: see
    // core/document/document_fit.h), with the fit's report (its confidence) when one is given;
    // undo brings both back. Reports `message`.
    void replace_widgets(WidgetSet next, const std::string& message, std::optional<FitReport> fit = std::nullopt);
    void undo();  // the pose in rig mode, the widgets otherwise
    void redo();

    // ---- the rig ----
    bool build_rig();     // from the current widgets; shows the rig and starts the weights
    void edit_widgets();  // back to the widgets, positions kept
    void show_rig();      // back to the built rig without rebuilding (Tab)
    bool rig_mode() const { return rig_mode_ && rig_; }
    const std::optional<Rig>& rig() const { return rig_; }
    const RigPose& pose() const { return pose_; }
    const RigState& rig_state() const { return rig_state_; }
    const PickWalkTable& pick_walk_table() const { return pick_walk_table_; }

    // ---- skin weights, computed off the caller's thread after each build ----
    void start_weights();  // (re)computes them in the background
    void cancel_weights(); // asks the job to stop; poll_weights reports it
    void stop_weights();   // cancels and waits: no result (tests that do not need weights)
    void poll_weights();   // once a frame: takes a finished result
    const WeightsJob* weights_job() const { return weights_job_.get(); }
    const std::optional<SkinWeights>& weights() const { return weights_; }

    // ---- what the skin shows ----
    void set_dual_quaternion(bool on);  // skin with DQS on the CPU instead of LBS on the GPU
    bool dual_quaternion() const { return dual_quaternion_; }
    void show_heat(int joint);          // the joint's weights as a heat map; -1 hides it
    int heat_joint() const { return heat_joint_; }
    std::vector<float> heat() const;    // per vertex, the heat map to draw (empty: none)
    const std::vector<glm::mat4>& skin_matrices() const { return skin_matrices_; }  // per joint

    // ---- the teaching view (issue #14) ----
    // Mechanisms switched off for teaching: rig_state() and the skin are evaluated without them.
    // A view setting: never saved, never exported, no undo step, nothing marked unsaved.
    void set_teach_switches(const TeachSwitches& switches);
    const TeachSwitches& teach_switches() const { return teach_switches_; }
    EvaluateOptions teach_options() const;  // valid until the switches or the rig change
    const std::vector<glm::vec3>& skinned_positions() const { return skinned_positions_; }
    const std::vector<glm::vec3>& skinned_normals() const { return skinned_normals_; }
    const Revisions& revisions() const { return revisions_; }

    // ---- weight painting (document_paint.cpp) ----
    // The Paint Weights mode: in rig mode, Ctrl+Z undoes strokes and weight commands (the pose's
    // undo comes back on leaving it). Everything below needs the rig and its weights.
    void set_paint_mode(bool on);
    bool paint_mode() const { return paint_.active && rig_mode(); }
    bool can_paint() const { return rig_ && weights_.has_value(); }
    const PaintSurface* paint_surface();  // the brush's surface for the open mesh (built once)
    void begin_stroke();
    void paint_dab(const Brush& brush, const Dab& dab);  // live; the stroke is one undo step
    void end_stroke();
    void set_joint_locked(int joint, bool locked);
    bool joint_locked(int joint) const { return paint_.locks.is_locked(joint); }
    bool smooth_joint_weights(int joint, int iterations = 4, float strength = 0.5f);
    bool prune_weights(float threshold);
    bool mirror_weights(bool left_to_right);     // left is +x
    bool reset_weights();                        // back to the automatic weights
    bool reheat_joint(int joint, float blend = 1.0f);  // the joint and the joints around it
    int heaviest_joint(int vertex) const;        // the joint with most weight at a vertex, or -1
    const std::optional<SkinWeights>& automatic_weights() const { return paint_.automatic; }
    const std::vector<int>& joint_mirror() const { return paint_.bone_mirror; }
    std::vector<std::string> joint_names() const;

    // ---- posing: the control selection, which pose edits act on ----
    void select_control(int control, SelectMode mode = SelectMode::Replace);  // -1 with Replace clears
    void walk(WalkDirection direction);  // pick-walk from the active control (arrow keys)
    // A click that grabs a control: selects it, and when it is the inactive side of an IK/FK limb
    // (core/document/ikfk_grab.h) switches that limb to its mode, matched, reported in the status
    // bar. Returns true when it switched.
    bool grab_control(int control, SelectMode mode = SelectMode::Replace);
    const std::vector<int>& control_selection() const { return control_selection_; }  // the active one last
    int active_control() const { return control_selection_.empty() ? -1 : control_selection_.back(); }
    const RigModule* active_limb() const;  // the limb module of the active control, if any

    // A drag or a field edit is one undo step however many changes it makes: edit_pose sets
    // the pose live (and evaluates it), end_pose_edit records the step.
    void begin_pose_edit();
    void edit_pose(const RigPose& next);
    void end_pose_edit();
    void set_pose(const RigPose& next, const std::string& what);  // one step, reported
    void reset_selected_controls();
    void reset_all_controls();
    bool switch_ikfk();  // the active control's limb to the other mode, matched
    void mirror_current_pose();

    // ---- the pose library ----
    // Blends the library pose in by `weight` (0..1), mirrored if asked; with `selected_only`
    // only the selected controls take it (a hand pose on one hand).
    void apply_library_pose(int index, bool mirrored, float weight, bool selected_only = false);
    void add_library_pose(const std::string& name, std::string thumbnail_png);  // the current pose
    void delete_library_pose(int index);
    bool import_poses(const std::string& path);  // a pose file, or another character's project (transferred)
    bool export_pose(const std::string& path);   // the current pose as a pose file

    // ---- animation (document_anim.cpp; see core/document/document_anim.h) ----
    // Clips are the project's; the current clip's keys show at the current frame. Key and clip
    // edits are undo steps (with the rig's pose edits, in order); the frame, the clip chosen,
    // auto-key and playback are not. Keying without a clip makes one ("clip", 24 fps, 1..24).
    const std::vector<Clip>& clips() const { return scene_.project.clips; }
    int current_clip() const { return anim_.clip; }
    const Clip* clip() const;  // the current clip, or nullptr
    float current_frame() const { return anim_.frame; }
    bool add_clip(const std::string& name, int fps = 24, int start = 1, int end = 24);  // becomes current
    bool remove_clip(int index);
    void set_current_clip(int index);
    bool set_clip_range(int start, int end);
    bool set_clip_fps(int fps);
    void set_frame(float frame);  // the current clip sampled into the pose
    void set_key_interpolation(Interpolation interp) { anim_.interp = interp; }
    Interpolation key_interpolation() const { return anim_.interp; }
    void key_selected();                          // S: every channel of the selected controls
    void key_all();                               // every control
    void key_channel(int control, int channel);   // one channel (0..5) from the channel box
    void key_attribute(int attribute);            // one attribute from the channel box
    int delete_keys_here();                       // the selected controls' keys on this frame (all with none selected)
    int move_keys(float from, float to);          // likewise, from one frame to another
    void copy_keys();                             // the selected controls' keys on this frame
    void paste_keys(bool mirrored);               // on this frame
    void set_auto_key(bool on);
    bool auto_key() const { return anim_.auto_key; }
    void set_playing(bool on);
    bool playing() const { return anim_.playing; }
    void set_loop(bool on) { anim_.loop = on; }
    bool loop() const { return anim_.loop; }
    void advance(double seconds);  // playback: the frame moves by seconds x fps, looping or stopping at the end
    void step_frame(int direction);  // one frame back (-1) or on (+1), wrapping in the range
    void step_key(int direction);    // to the previous or next key of the selected controls (all with none)
    // The skinning matrices of another frame: the current clip sampled there over the pose and
    // evaluated (the onion skin's ghosts, core/document/onion_skin.h). Empty without a rig.
    std::vector<glm::mat4> skin_matrices_at(float frame) const;
    std::vector<float> selected_keyed_frames() const;  // the ticks: frames keyed on the selected controls
    // The dope sheet's row drag: one control's keys on `from` moved to `to` (one undo step).
    int move_control_keys(const std::string& control, float from, float to);
    // The curve view's edit of one key of one channel (0..5): the key on old_frame moved to
    // new_frame (a whole frame, or old_frame itself, in the clip's range and not onto another
    // key) with `value`; refused (false, reported) otherwise. The pose takes the clip at the
    // current frame. One undo step, or, between begin_key_drag and end_key_drag, live edits
    // that end_key_drag records as one step (none when nothing changed).
    bool set_key(int control, int channel, float old_frame, float new_frame, float value);
    void begin_key_drag();
    void end_key_drag();

    // Keys from the pose library and keyed IK/FK switches (document_pose_keys.cpp), one undo
    // step each. apply_library_pose_as_key applies the pose as apply_library_pose does, then keys
    // at the current frame every control it sets: those the pose names (their partners when
    // mirrored), those it changed and those the clip animates (so the frame shows the pose),
    // only the selected ones with `selected_only`. The pose library's Apply comes here while
    // auto-key is on.
    void apply_library_pose_as_key(int index, bool mirrored, float weight = 1.0f, bool selected_only = false);
    // Maya's IK/FK match + key, on the active control's limb at the current frame F: the limb is
    // switched, matched, and keyed at F (the switch attribute stepped, the controls of the mode it
    // goes to, and whatever else the matching moved); the same curves get the state before the
    // switch on F - 1 where they have no key there, so the limb does not pop before F. K does this
    // while auto-key is on.
    bool switch_ikfk_keyed();
    void switch_limb_keyed(const RigModule& limb, const std::string& what);

    // Clips by name (document_clips.cpp), one undo step each. A name is refused, with the reason
    // reported, when it is empty, "all" (the command line's word for every clip), holds a comma
    // (--clips takes NAME,NAME) or names another clip; clip_name_problem says why ("" when fine;
    // `index` is the clip being renamed, -1 for a new one).
    std::string clip_name_problem(const std::string& name, int index = -1) const;
    bool rename_clip(int index, const std::string& name);
    bool duplicate_clip(int index);  // "NAME copy" (then "NAME copy 2"...), after it, made current

    // ---- messages: the status bar's last line, and every report since the app printed them ----
    void report(const std::string& message, bool error = false);  // status and log
    void show_status(const std::string& message);                 // status only
    void log(const std::string& message);                         // log only
    const std::string& status() const { return status_; }
    bool status_is_error() const { return status_is_error_; }
    std::vector<std::string> take_messages() { return std::exchange(messages_, {}); }

private:
    void widgets_edited();         // checks stale, unsaved
    void pose_changed(bool frame_change = false);  // evaluates the rig, the skinning matrices and the CPU skin
    void show_rest_mesh();         // the CPU-skinned vertices back to the rest mesh
    void capture_project_pose();   // the current pose into the project, by name
    RigPose pose_from_names(const NamedPose& named);  // what of it the rig has (skipped names reported)
    void library_changed();
    void weights_edited(const SkinWeights& before, const std::string& what);  // one undo step, views told
    void weights_changed();          // revisions, CPU skin, the project's painted record
    void capture_project_weights();  // the painted record from weights_ against the automatic ones
    void arrive_weights(SkinWeights automatic);  // the job's result, with the project's painting over it

    void adopt(Scene next);  // a new scene (opened, turned or read again): weights, rig and widget history go
    bool refit_character(const std::function<Scene()>& refitted);  // turn_character, reread_character

    Scene scene_;
    bool dirty_ = false, autosaved_ = true;
    std::string status_;
    bool status_is_error_ = false;
    std::vector<std::string> messages_;

    UndoStack history_;
    std::optional<WidgetSet> edit_start_;
    std::optional<GuideContext> guide_context_;  // per mesh
    WidgetSet defaults_;                         // the template as placed: its bend directions
    std::vector<GuideIssue> checks_;
    bool checks_dirty_ = true;

    std::optional<Rig> rig_;
    RigPose pose_;
    RigState rig_state_;
    bool rig_mode_ = false;
    PickWalkTable pick_walk_table_;
    std::vector<int> control_selection_;
    PoseHistory pose_history_;
    std::optional<RigPose> pose_edit_start_;

    KeyState key_start();  // the state before a key edit (closing an open pose edit first)
    void key_edit(const KeyState& before, const std::string& what);  // one undo step, reported
    void note_rig_step(bool key);
    void restore_key_state(KeyState&& state);
    void sample_current_clip(float frame, RigPose& pose) const;  // keyed controls from the current clip  // undo or redo of a key edit; the current clip kept valid
    void auto_key_edit(const RigPose& start);  // keys the controls changed since `start` (auto-key)  // a new rig-mode undo step: clears both redos
    std::vector<std::string> selected_control_names() const;
    Clip* edit_clip();             // the current clip, made when there is none

    AnimSession anim_;
    PaintSession paint_;
    std::unique_ptr<WeightsJob> weights_job_;
    std::optional<SkinWeights> weights_;
    bool dual_quaternion_ = false;
    int heat_joint_ = -1;
    TeachSwitches teach_switches_;
    TeachEvaluation teach_;
    std::vector<glm::mat4> inverse_bind_, skin_matrices_;  // per joint; inverse binds per build
    std::vector<glm::vec3> skinned_positions_, skinned_normals_;
    Revisions revisions_;
};

}  // namespace rs
