#include "ui/app_window.h"

#include "render/gl.h"
#include "render/gl_context.h"
#include "render/document_buffers.h"
#include "render/onion_drawing.h"
#include "render/pose_thumbnail.h"
#include "render/scene_renderer.h"
#include "ui/control_looks.h"
#include "ui/export_panel.h"
#include "ui/fit_panel.h"
#include "ui/panels.h"
#include "ui/quit_prompt.h"
#include "ui/rig_graph_panel.h"
#include "ui/rig_panels.h"
#include "ui/teach_panel.h"
#include "ui/test_hooks.h"
#include "ui/thumbnail_textures.h"
#include "ui/view_state.h"
#include "ui/timeline_panel.h"
#include "ui/viewport_input.h"
#include "ui/widget_selection.h"
#include "ui/window_screenshot.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rs {

namespace {

void print_widget_positions(const Document& doc, const Camera& camera, int width, int height) {
    for (const Widget& w : doc.widgets().widgets) {
        const glm::vec3 s = camera.project(w.position, width, height);
        std::printf("widget %s %.1f %.1f\n", w.def.name.c_str(), s.x, s.y);
    }
}

struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // layout is fixed; no imgui.ini next to the user's files
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
};

void update_title(GLFWwindow* window, const Document& doc, std::string& shown) {
    const Scene& scene = doc.scene();
    const std::string& name = scene.project_path.empty() ? scene.project.mesh_path : scene.project_path;
    const std::string title = std::string(doc.dirty() ? "* " : "") + name + " - RigStudio";
    if (title != shown) glfwSetWindowTitle(window, title.c_str());
    shown = title;
}

// The manipulator's handles on screen, for GUI tests: "MODE x0 y0 x1 y1 x2 y2 x3 y3", a point to
// grab each by (70% along an arrow, a point on a ring; the last is the centre square or view ring).
void hook_manipulator(const Document& doc, const Camera& camera, const Manipulator& m, int width, int height) {
    if (!test_hooks_enabled()) return;
    std::string value = "none";
    if (m.shown_mode(doc) != ManipulatorMode::Select) {
        value = m.shown_mode(doc) == ManipulatorMode::Translate ? "translate" : "rotate";
        for (int k = 0; k < 4; ++k) {
            const glm::vec3 s = camera.project(m.grab_point(doc, camera, height, k), width, height);
            char xy[48];
            std::snprintf(xy, sizeof xy, " %.1f %.1f", s.x, s.y);
            value += xy;
        }
    }
    test_hook("manipulator", value);
}

// The pose library's Save: the thumbnail is rendered off-screen here, where GL is current.
void save_requested_pose(Document& doc, ViewState& view) {
    if (!view.request_save_pose || !doc.rig()) return;
    std::string png;
    if (doc.weights()) {
        try {
            png = render_pose_thumbnail(doc.scene(), *doc.rig(), doc.pose(), *doc.weights(), 128);
        } catch (const std::exception& e) {
            doc.log(std::string("thumbnail: ") + e.what());
        }
    }
    doc.add_library_pose(*view.request_save_pose, std::move(png));
    view.request_save_pose.reset();
}

// The frame loop; everything holding GL or ImGui state lives here so it is released while
// the window (and its context) still exists.
void run_loop(GLFWwindow* window, Document& doc) {
    ImGuiSession imgui(window);
    SceneRenderer renderer;
    DocumentBuffers buffers;
    ThumbnailTextures thumbnails;
    std::vector<OverlayLine> overlay;
    ViewportInput input;
    ViewState view;
    TimelineView timeline;  // ui/timeline_panel.h
    OnionSkin onion;        // the ghosts' frames, cached (core/document/onion_skin.h)
    std::vector<GhostDraw> ghosts;
    const bool test_hooks = std::getenv("RIGSTUDIO_TEST_HOOKS") != nullptr;
    std::string title;
    double last_autosave = glfwGetTime();
    bool first_frame = true;
    long frame_count = 0;

    bool quit = false;
    while (!quit) {
        // Redraw on input and a few times a second, or at 60 Hz while a progress bar runs.
        glfwWaitEventsTimeout(doc.weights_job() || doc.playing() ? 1.0 / 60.0 : 0.25);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        int width, window_height;
        glfwGetFramebufferSize(window, &width, &window_height);
        // The 3D view ends above the timeline (and the status bar under it), so nothing it
        // shows hides behind them: its height in framebuffer pixels, drawn at the window's top.
        const float below = doc.rig_mode() ? 26.0f + timeline_height(doc, timeline) : 0.0f;
        const int height = window_height - int(std::lround(below * ImGui::GetIO().DisplayFramebufferScale.y));
        if (width <= 0 || height <= 0) {  // minimised
            ImGui::EndFrame();
            continue;
        }
        view.follow(doc);
        input.update(doc, view, width, height);
        if (!ImGui::GetIO().WantTextInput) teach_keys(doc, view.teach);
        if (test_hooks) {  // the camera's turn in degrees (orbit speed), the widget selection's indices
            char turn[64];
            std::snprintf(turn, sizeof turn, "%.2f %.2f", glm::degrees(view.camera.yaw), glm::degrees(view.camera.pitch));
            test_hook("camera", turn);
            std::string selection = "none";
            for (int i : selected_widgets(view, doc.widgets())) selection += " " + std::to_string(i);
            test_hook("widgets-selected", selection);
            test_hook("view", std::to_string(width) + " " + std::to_string(height));  // the 3D view's size
        }
        doc.update_checks();
        doc.poll_weights();
        advance_playback(doc, timeline, glfwGetTime());
        draw_main_menu(doc, view);
        draw_widget_panel(doc, view);
        draw_rig_side_panel(doc, view, thumbnails);
        draw_status_bar(doc);
        draw_timeline(doc, timeline, view.onion);
        draw_file_dialogs(doc, view);
        draw_export_window(doc, view.export_window);
        draw_teach_panel(doc, view.teach);
        draw_rig_graph_panel(doc, view.teach);
        save_requested_pose(doc, view);
        quit = quit_prompt(doc, view, glfwWindowShouldClose(window));
        glfwSetWindowShouldClose(window, GLFW_FALSE);  // the prompt decides

        view.follow(doc);  // a file opened or an undo made this frame
        view.markers.follow(doc);
        for (const std::string& problem : buffers.sync(doc, renderer)) doc.report(problem, true);  // a texture, once
        const WidgetMarks marks = fit_marks(doc, view);
        DrawOptions draw;
        draw.marks = &marks;
        draw.xray = view.xray(doc);  // each mode its own
        draw.materials = view.show_materials;
        draw.selected_widget = view.selected_widget;
        const std::vector<int> widget_selection = selected_widgets(view, doc.widgets());
        draw.selected_widgets = &widget_selection;
        std::vector<ControlLook> looks = control_looks(doc, view);
        apply_build_playback(doc, view.teach, looks);  // the teaching view's build playback hides later stages
        draw.control_looks = &looks;
        if (doc.rig_mode()) {
            draw.rig = &*doc.rig();
            draw.rig_state = &doc.rig_state();
            draw.selected_controls = &doc.control_selection();
            input.manipulator.overlay(doc, view.camera, height, overlay);
            teach_overlay(doc, view.teach, view.camera, height, overlay);
            draw.overlay = &overlay;
            hook_manipulator(doc, view.camera, input.manipulator, width, height);
            const bool rest_view = doc.paint_mode() && view.paint.show_rest;  // V in Paint Weights
            if (doc.weights() && !doc.dual_quaternion() && !rest_view) draw.skin_matrices = &doc.skin_matrices();  // GPU LBS
            // The onion skin's ghosts are GPU-skinned, by LBS or (as the CPU-skinned mesh) DQS.
            ghosts = doc.weights() && !rest_view ? ghost_draws(onion.ghosts(doc, view.onion), view.onion) : std::vector<GhostDraw>{};
            draw.ghosts_dual_quaternion = doc.dual_quaternion();
            draw.ghosts = &ghosts;
            if (test_hooks) test_hook("onion", std::to_string(ghosts.size()) + " " + std::to_string(onion.evaluated()));
            view.paint.draw_cursor(doc, view.camera, width, height);
        }
        draw.viewport_y = window_height - height;
        renderer.draw(doc.widgets(), doc.scene().bounds, view.camera, width, height, draw);
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        save_screenshot_if_asked(doc, width, window_height);
        glfwSwapBuffers(window);

        for (const std::string& m : doc.take_messages()) std::printf("rigstudio: %s\n", m.c_str());  // saves, errors too
        update_title(window, doc, title);
        if (first_frame) {
            if (test_hooks) print_widget_positions(doc, view.camera, width, height);
            std::printf("rigstudio: ready\n");
            first_frame = false;
        }
        if (test_hooks) std::printf("frame %ld\n", ++frame_count);  // lets GUI tests wait for input to be handled
        std::fflush(stdout);
        if (glfwGetTime() - last_autosave > 60.0) {
            doc.autosave();
            last_autosave = glfwGetTime();
        }
    }
}

}  // namespace

int run_gui(const GuiOptions& options) {
    Document doc;
    if (!doc.open(options.file, options.open)) {
        std::fprintf(stderr, "rigstudio: %s\n", doc.status().c_str());
        return 1;
    }
    GLFWwindow* window = nullptr;
    try {
        window = create_gl_window(options.width, options.height, "RigStudio", true);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rigstudio: %s\n", e.what());
        return 1;
    }
    glfwSwapInterval(1);
    run_loop(window, doc);
    doc.autosave();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}

}  // namespace rs
