#include "ui/app_window.h"

#include "render/gl.h"
#include "render/gl_context.h"
#include "render/pose_thumbnail.h"
#include "render/scene_renderer.h"
#include "ui/editor.h"
#include "ui/export_panel.h"
#include "ui/panels.h"
#include "ui/rig_panels.h"
#include "ui/test_hooks.h"
#include "ui/thumbnail_textures.h"
#include "ui/viewport_input.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>

namespace rs {

namespace {

void print_widget_positions(const Editor& editor, int width, int height) {
    const WidgetSet& set = editor.scene.project.widgets;
    for (const Widget& w : set.widgets) {
        const glm::vec3 s = editor.camera.project(w.position, width, height);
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

void update_title(GLFWwindow* window, const Editor& editor, std::string& shown) {
    const std::string& name = editor.scene.project_path.empty() ? editor.scene.project.mesh_path : editor.scene.project_path;
    const std::string title = std::string(editor.dirty ? "* " : "") + name + " - RigStudio";
    if (title != shown) glfwSetWindowTitle(window, title.c_str());
    shown = title;
}

// The manipulator's handle tips on screen, for GUI tests: "MODE x0 y0 x1 y1 x2 y2".
void hook_manipulator(const Editor& editor, const Manipulator& m, int width, int height) {
    if (!test_hooks_enabled()) return;
    std::string value = "none";
    const auto handles = m.handles(editor, editor.camera, height);
    if (!handles.empty()) {
        value = m.shown_mode(editor) == ManipulatorMode::Translate ? "translate" : "rotate";
        for (int k = 0; k < 3; ++k) {  // translate: 70% along the shaft; rotate: a point on the ring
            const auto& seg = handles[k].segments;
            const glm::vec3 p = m.shown_mode(editor) == ManipulatorMode::Translate ? glm::mix(seg[0], seg[1], 0.7f) : seg[0];
            const glm::vec3 s = editor.camera.project(p, width, height);
            char xy[48];
            std::snprintf(xy, sizeof xy, " %.1f %.1f", s.x, s.y);
            value += xy;
        }
    }
    test_hook("manipulator", value);
}

// The pose library's Save: the thumbnail is rendered off-screen here, where GL is current.
void save_requested_pose(Editor& editor, ViewportState& state) {
    if (!state.request_save_pose || !editor.rig) return;
    std::string png;
    if (editor.weights) {
        try {
            png = render_pose_thumbnail(editor.scene, *editor.rig, editor.pose, *editor.weights, 128);
        } catch (const std::exception& e) {
            editor.messages.push_back(std::string("thumbnail: ") + e.what());
        }
    }
    editor.add_library_pose(*state.request_save_pose, std::move(png));
    state.request_save_pose.reset();
}

// The frame loop; everything holding GL or ImGui state lives here so it is released while
// the window (and its context) still exists.
void run_loop(GLFWwindow* window, Editor& editor) {
    ImGuiSession imgui(window);
    SceneRenderer renderer;
    ThumbnailTextures thumbnails;
    std::vector<OverlayLine> overlay;
    ViewportInput input;
    ViewportState state;
    const bool test_hooks = std::getenv("RIGSTUDIO_TEST_HOOKS") != nullptr;
    std::string title;
    double last_autosave = glfwGetTime();
    bool first_frame = true;
    long frame_count = 0;

    while (!glfwWindowShouldClose(window) && !state.request_quit) {
        // Redraw on input and a few times a second, or at 60 Hz while a progress bar runs.
        glfwWaitEventsTimeout(editor.weights_job ? 1.0 / 60.0 : 0.25);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        int width, height;
        glfwGetFramebufferSize(window, &width, &height);
        if (width <= 0 || height <= 0) {  // minimised
            ImGui::EndFrame();
            continue;
        }
        input.update(editor, state, width, height);
        editor.update_checks();
        editor.poll_weights();
        draw_main_menu(editor, state);
        draw_widget_panel(editor, state);
        draw_rig_side_panel(editor, state, thumbnails);
        draw_status_bar(editor);
        draw_file_dialogs(editor, state);
        draw_export_window(editor);
        save_requested_pose(editor, state);

        if (editor.mesh_changed) {
            renderer.set_mesh(editor.scene.mesh);
            editor.mesh_changed = false;
        }
        if (editor.weights_changed && editor.weights) {
            renderer.set_skin(*editor.weights);
            editor.weights_changed = false;
        }
        if (editor.vertices_changed) {
            renderer.set_vertices(editor.skinned_positions, editor.skinned_normals);
            editor.vertices_changed = false;
        }
        if (editor.heat_changed) {
            renderer.set_heat(editor.rig_mode ? editor.heat_of(editor.heat_joint) : std::vector<float>());
            editor.heat_changed = false;
        }
        DrawOptions draw;
        draw.xray = editor.scene.project.options.xray;
        draw.selected_widget = editor.selected;
        if (editor.rig_mode && editor.rig) {
            draw.rig = &*editor.rig;
            draw.rig_state = &editor.rig_state;
            draw.selected_controls = &editor.control_selection;
            input.manipulator.overlay(editor, editor.camera, height, overlay);
            draw.overlay = &overlay;
            hook_manipulator(editor, input.manipulator, width, height);
            if (editor.weights && !editor.dual_quaternion) draw.skin_matrices = &editor.skin_matrices;  // GPU LBS
        }
        renderer.draw(editor.scene.project.widgets, editor.scene.bounds, editor.camera, width, height, draw);
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(window);

        for (const std::string& m : editor.messages) std::printf("rigstudio: %s\n", m.c_str());  // saves, errors too
        editor.messages.clear();
        update_title(window, editor, title);
        if (first_frame) {
            if (test_hooks) print_widget_positions(editor, width, height);
            std::printf("rigstudio: ready\n");
            first_frame = false;
        }
        if (test_hooks) std::printf("frame %ld\n", ++frame_count);  // lets GUI tests wait for input to be handled
        std::fflush(stdout);
        if (glfwGetTime() - last_autosave > 60.0) {
            editor.autosave();
            last_autosave = glfwGetTime();
        }
    }
}

}  // namespace

int run_gui(const GuiOptions& options) {
    Editor editor;
    if (!editor.open(options.file, options.open)) {
        std::fprintf(stderr, "rigstudio: %s\n", editor.status.c_str());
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
    run_loop(window, editor);
    editor.autosave();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}

}  // namespace rs
