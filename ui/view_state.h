// What the ImGui side keeps of its own: the camera, the widget selection highlight, which
// windows are open, the dialogs' and windows' fields, and per-rig layouts. Everything the
// user edits lives in the Document; panels read it and call its commands.
#pragma once
#include "core/document/document.h"
#include "core/document/onion_skin.h"
#include "render/camera.h"
#include "ui/export_panel.h"
#include "ui/marker_mode.h"
#include "ui/paint_mode.h"
#include "ui/picker_layout.h"
#include "ui/teach_panel.h"

#include <optional>
#include <string>
#include <vector>

namespace rs {

struct ViewState {
    Camera camera;
    int selected_widget = -1;  // highlighted, moved by the position fields, parent of Add part
    std::vector<int> selected_widgets;  // the whole selection, the active one last (ui/widget_selection.h)
    bool children_follow = true;        // a dragged widget moves the widgets below it

    // Requests from the menus and keys, handled where they can be (dialogs, GL for thumbnails).
    bool request_save_as = false, request_open = false, request_quit = false;
    bool quit_prompt_open = false;  // "Unsaved changes" is showing (ui/quit_prompt.h)
    bool xray_pose = true;          // x-ray while posing; widget mode keeps the project's own
    bool request_import_pose = false, request_export_pose = false;
    std::optional<std::string> request_save_pose;  // a name: the app renders the thumbnail and saves

    bool show_picker = true;
    bool show_confidence = true;  // amber rings on the widgets the fit is least sure of
    MarkerMode markers;           // the Markers mode (ui/fit_panel.h)
    PaintMode paint;              // the Paint Weights mode's brush and view (ui/paint_mode.h)
    // IK/FK clarity: the inactive side of each limb is dimmed, or hidden; grabbing one of its
    // controls switches the limb (matched). show_controls off shows the posed mesh alone.
    bool hide_inactive = false, switch_on_grab = true, show_controls = true;
    bool show_materials = true;  // the mesh's base colours and textures; off: one flat grey
    OnionSettings onion;         // ghosts of other frames (O, the timeline's checkbox)
    char save_path[1024] = "", open_path[1024] = "", pose_in[1024] = "", pose_out[1024] = "";
    char pose_name[64] = "pose";  // the pose library's fields
    float pose_blend = 50.0f;     // percent
    bool pose_selected_only = false;
    ExportWindow export_window;
    TeachView teach;  // the teaching view: Explain (T), the rig graph (G), the overlays (ui/teach_panel.h)

    uint64_t picker_rig = 0;  // the rig revision the picker layout was made for
    PickerLayout picker_layout;
    uint64_t framed_mesh = 0;      // the mesh revision the camera was framed on
    std::string framed_mesh_path;  // and the mesh file it was read from

    // Once a frame: a newly opened mesh gets the perspective view framed on it and no
    // selection (the same mesh turned or opened again keeps the direction it is seen from); a widget selection past the widgets' end (after an undo) is dropped.
    void follow(const Document& doc);
    void frame_all(const Document& doc);
    void frame_selected(const Document& doc);  // the active control in rig mode, else the widget
    void set_view(View view, const Document& doc);
    // X-ray per mode: posing keeps its own (view state), fitting the project's option, so turning
    // it off to look at the posed body leaves the widgets visible inside it.
    bool xray(const Document& doc) const;
    void toggle_xray(Document& doc);
};

}  // namespace rs
