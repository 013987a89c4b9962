// The translate manipulator does what the cursor does (issue #17, item 1), checked numerically
// in every view (front, side, top orthographic; perspective), in local and world axes, on
// biped and quadruped IK controls:
// - the centre square keeps the control exactly under the cursor at its own view depth: a drag
//   of N pixels moves it N pixels' worth in the view plane and not at all in depth;
// - an arrow moves the control along its axis only, by the cursor's motion projected on the
//   arrow's screen line: the control's image lands on that projection, and in the orthographic
//   views the world distance is N pixels' worth divided by the arrow's foreshortening;
// - an arrow seen end on is hidden, and the centre square wins over the arrows under it (the
//   bug: the square's click took the Z arrow and sent the arm 18 units along Z).
#include "core/document/document.h"
#include "render/camera.h"
#include "support/test_support.h"
#include "ui/manipulator.h"

#include <cmath>

using namespace rs;

namespace {

constexpr int kW = 1200, kH = 800;

struct Rigged {
    Document doc;
    explicit Rigged(const char* sample) {
        EXPECT_TRUE(doc.open(bundled_sample(sample))) << doc.status();
        EXPECT_TRUE(doc.build_rig()) << doc.status();
        doc.stop_weights();
    }
    glm::vec3 at(int c) const { return glm::vec3(doc.rig_state().world[doc.rig()->controls[c].node][3]); }
};

glm::vec2 screen(const Camera& camera, const glm::vec3& p) { return glm::vec2(camera.project(p, kW, kH)); }

// The views under test, each framed on the whole character and then zoomed in on a point off
// the control (as after F on another control), where a tilted view plane showed the bug.
std::vector<std::pair<std::string, Camera>> views(const Document& doc, const glm::vec3& control) {
    std::vector<std::pair<std::string, Camera>> out;
    for (auto [name, view] : {std::pair{"front", View::Front}, {"side", View::Side}, {"top", View::Top}, {"persp", View::Persp}}) {
        Camera c;
        c.set_view(view);
        c.frame(doc.scene().bounds);
        out.push_back({name, c});
        c.target = glm::mix(c.target, control, 0.7f);
        c.distance *= 0.35f;
        out.push_back({std::string(name) + " zoomed", c});
    }
    return out;
}

// Drags from `from` to `to` in `steps` moves, as the mouse does.
void drag(Manipulator& m, Document& doc, const Camera& camera, glm::vec2 from, glm::vec2 to, int steps = 8) {
    ASSERT_TRUE(m.begin_drag(doc, camera, from, kW, kH));
    for (int i = 1; i <= steps; ++i) m.drag(doc, camera, glm::mix(from, to, float(i) / steps), kW, kH);
    m.end_drag(doc);
}

struct Counts {
    int squares = 0, arrows = 0, hidden = 0;
};

// Every handle of the translate manipulator on `control`, in every view and both spaces.
Counts check_control(const char* sample, const char* control_name) {
    Counts n;
    Rigged r(sample);
    const int c = r.doc.rig()->find_control(control_name);
    EXPECT_GE(c, 0) << control_name;
    if (c < 0) return n;
    r.doc.select_control(c);
    for (ManipulatorSpace space : {ManipulatorSpace::World, ManipulatorSpace::Local}) {
        for (const auto& [view_name, camera] : views(r.doc, r.at(c))) {
            const std::string where = std::string(sample) + " " + control_name + " " + view_name +
                                      (space == ManipulatorSpace::World ? " world" : " local");
            Manipulator m;
            m.mode = ManipulatorMode::Translate;
            m.space = space;
            const glm::vec3 forward = glm::normalize(camera.target - camera.eye());
            for (int axis = 0; axis < 4; ++axis) {
                r.doc.reset_all_controls();
                const glm::vec3 start = r.at(c);
                const float pixel = camera.pixel_size_at(start, kH);
                const auto handles = m.handles(r.doc, camera, kH);
                if (axis < 3 && handles[axis].segments.empty()) {  // end on: hidden, so not grabbed
                    ++n.hidden;
                    continue;
                }
                const glm::vec3 grab_world = m.grab_point(r.doc, camera, kH, axis);
                const glm::vec2 grab = screen(camera, grab_world);
                EXPECT_EQ(m.hit(r.doc, camera, grab, kW, kH), axis) << where << " axis " << axis;
                if (axis == 3) {
                    // The centre square: 60 px right and 45 px down, 75 px in all.
                    const glm::vec2 motion(60.0f, 45.0f);
                    drag(m, r.doc, camera, grab, grab + motion);
                    const glm::vec3 moved = r.at(c) - start;
                    EXPECT_NEAR(glm::length(moved), 75.0f * pixel, 0.01f * 75.0f * pixel) << where;
                    EXPECT_LT(std::fabs(glm::dot(moved, forward)), 1e-4f * 75.0f * pixel) << where << ": moved in depth";
                    EXPECT_LT(glm::length(screen(camera, r.at(c)) - (screen(camera, start) + motion)), 0.75f) << where;
                    ++n.squares;
                    continue;
                }
                // An arrow: 60 px along its screen direction, plus 25 px across it that must do nothing.
                const glm::vec3 axis_world = glm::normalize(handles[axis].segments[1] - handles[axis].segments[0]);
                const glm::vec2 dir = glm::normalize(screen(camera, start + axis_world * pixel * 50.0f) - screen(camera, start));
                const glm::vec2 across(-dir.y, dir.x);
                drag(m, r.doc, camera, grab, grab + 60.0f * dir + 25.0f * across);
                const glm::vec3 moved = r.at(c) - start;
                const float along = glm::dot(moved, axis_world);
                EXPECT_GT(along, 0.0f) << where << " axis " << axis;
                EXPECT_LT(glm::length(moved - along * axis_world), 1e-3f * std::fabs(along) + 1e-7f)
                    << where << " axis " << axis << ": left its axis";
                // The grabbed point of the arrow went under the cursor's projection on the arrow's line
                // (in perspective the origin goes less far: it is nearer or farther than the grab).
                EXPECT_LT(glm::length(screen(camera, grab_world + moved) - (grab + 60.0f * dir)), 0.6f) << where << " axis " << axis;
                if (camera.ortho) {  // N pixels' worth, over the arrow's foreshortening
                    const float cos_view = glm::dot(axis_world, forward);
                    const float expected = 60.0f * pixel / std::sqrt(1.0f - cos_view * cos_view);
                    EXPECT_NEAR(along, expected, 0.01f * expected) << where << " axis " << axis;
                }
                ++n.arrows;
            }
        }
    }
    return n;
}

}  // namespace

TEST(ManipulatorDrag, BipedArmAndFootFollowTheCursorInEveryView) {
    for (const char* name : {"L_armIk_ctrl", "L_legIk_ctrl", "R_armIk_ctrl"}) {
        const Counts n = check_control("biped", name);
        EXPECT_EQ(n.squares, 16) << name;      // 8 cameras x 2 spaces
        EXPECT_GE(n.arrows, 16 * 3 - 12) << name;  // the front, side and top views hide one world arrow each
        EXPECT_EQ(n.arrows + n.hidden, 48) << name;
    }
}

TEST(ManipulatorDrag, QuadrupedFeetFollowTheCursorInEveryView) {
    for (const char* name : {"L_hindLegIk_ctrl", "L_frontLegIk_ctrl"}) {
        const Counts n = check_control("quadruped", name);
        EXPECT_EQ(n.squares, 16) << name;
        EXPECT_EQ(n.arrows + n.hidden, 48) << name;
    }
}

// The case: the arm's IK control in the front view, its centre square dragged down
// 175 px. It used to go 18 units along Z (the click took the end-on Z arrow).
TEST(ManipulatorDrag, FrontViewCentreSquareDragStaysInTheViewPlane) {
    Rigged r("biped");
    const int c = r.doc.rig()->find_control("L_armIk_ctrl");
    r.doc.select_control(c);
    for (ManipulatorSpace space : {ManipulatorSpace::Local, ManipulatorSpace::World}) {
        r.doc.reset_all_controls();
        Camera camera;
        camera.set_view(View::Front);
        camera.frame(r.doc.scene().bounds);
        Manipulator m;
        m.mode = ManipulatorMode::Translate;
        m.space = space;
        const glm::vec3 start = r.at(c);
        const glm::vec2 centre = screen(camera, start);
        EXPECT_EQ(m.hit(r.doc, camera, centre + glm::vec2(3.0f, -2.0f), kW, kH), 3);
        drag(m, r.doc, camera, centre + glm::vec2(3.0f, -2.0f), centre + glm::vec2(3.0f, 173.0f), 12);
        const glm::vec3 moved = r.at(c) - start;
        const float expected = 175.0f * camera.pixel_size_at(start, kH);
        EXPECT_NEAR(-moved.y, expected, 0.01f * expected);
        EXPECT_LT(std::fabs(moved.z), 1e-5f);
        EXPECT_LT(std::fabs(moved.x), 1e-4f * expected);
    }
}

// The quadruped's hind foot in the side view: the centre square moves it forward and back
// (along Z), which it did not do at all before.
TEST(ManipulatorDrag, SideViewCentreSquareMovesTheQuadrupedFootSideways) {
    Rigged r("quadruped");
    const int c = r.doc.rig()->find_control("L_hindLegIk_ctrl");
    r.doc.select_control(c);
    Camera camera;
    camera.set_view(View::Side);
    camera.frame(r.doc.scene().bounds);
    Manipulator m;
    m.mode = ManipulatorMode::Translate;
    m.space = ManipulatorSpace::Local;
    const glm::vec3 start = r.at(c);
    const glm::vec2 centre = screen(camera, start);
    drag(m, r.doc, camera, centre, centre + glm::vec2(80.0f, 0.0f));
    const glm::vec3 moved = r.at(c) - start;
    const float expected = 80.0f * camera.pixel_size_at(start, kH);
    // The side view looks along -X at the character's left: screen right is -Z (its back).
    EXPECT_NEAR(-moved.z, expected, 0.01f * expected);
    EXPECT_LT(std::fabs(moved.x) + std::fabs(moved.y), 1e-4f * expected);
}
