// The channel box's fields (issue #17, item 4), driven headless through ImGui with mouse
// events: a 58 px drag on a -180..180 field 150 px wide gives 34.8 degrees (it gave 150.9, the
// old slider jumping to the click), Shift a tenth of that, Ctrl ten times (clamped to the
// range), no jump on the click itself, and each wheel notch over the field 5 degrees.
#include "support/test_support.h"
#include "ui/channel_field.h"

#include <imgui.h>

using namespace rs;

namespace {

constexpr float kWidth = 150.0f;

// One ImGui context drawing one field at a known place, moved by scripted mouse frames.
struct Field {
    float value = 0.0f;
    int wheel_edits = 0;
    ImVec2 centre;
    Field() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(800, 600);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels;
        int w, h;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        frame({5, 5}, false);
        frame({5, 5}, false);
    }
    ~Field() { ImGui::DestroyContext(); }
    void frame(ImVec2 mouse, bool down, float wheel = 0.0f, bool shift = false, bool ctrl = false) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = mouse;
        io.MouseDown[0] = down;
        io.MouseWheel = wheel;
        io.KeyShift = shift;
        io.KeyCtrl = ctrl;
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(400, 200));
        ImGui::Begin("box");
        ImGui::SetNextItemWidth(kWidth);
        const FieldEdit e = channel_field("footRoll", &value, -180.0f, 180.0f, range_drag_speed(-180.0f, 180.0f, kWidth),
                                          360.0f / 72.0f, "%.2f deg");
        wheel_edits += e.wheel;
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        centre = ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
        ImGui::End();
        ImGui::Render();
    }
    // Press on the field, move `pixels` right in 10 moves, release; Shift/Ctrl held after the press.
    void drag(float pixels, bool shift = false, bool ctrl = false) {
        const ImVec2 start = centre;
        frame(start, true);
        frame(start, true);
        for (int i = 1; i <= 10; ++i) frame(ImVec2(start.x + pixels * i / 10.0f, start.y), true, 0.0f, shift, ctrl);
        frame(ImVec2(start.x + pixels, start.y), false, 0.0f, shift, ctrl);
        // Half a second before the next press, which would otherwise be a double click (typing).
        for (int i = 0; i < 30; ++i) frame(ImVec2(start.x + pixels, start.y), false);
    }
};

}  // namespace

TEST(ChannelField, SpeedsAndSteps) {
    EXPECT_FLOAT_EQ(range_drag_speed(-180.0f, 180.0f, 150.0f), 0.6f);  // 90 degrees over the width
    EXPECT_FLOAT_EQ(range_drag_speed(0.0f, 100.0f, 150.0f) * 150.0f, 25.0f);
    EXPECT_FLOAT_EQ(modified_step(2.0f, true, false), 0.2f);
    EXPECT_FLOAT_EQ(modified_step(2.0f, false, true), 20.0f);
    EXPECT_FLOAT_EQ(wheel_nudged(178.0f, 1.0f, 5.0f, -180.0f, 180.0f), 180.0f);
    EXPECT_FLOAT_EQ(wheel_nudged(1.0f, -2.0f, 5.0f, 0.0f, 0.0f), -9.0f);  // unbounded
}

TEST(ChannelField, A58PixelDragIsAFinePartOfTheRange) {
    Field f;
    f.drag(58.0f);
    EXPECT_NEAR(f.value, 58.0f * 0.6f, 0.02f);  // 34.8 degrees
    f.value = 0.0f;
    f.drag(58.0f, /*shift=*/true);
    EXPECT_NEAR(f.value, 3.48f, 0.02f);
    f.value = 0.0f;
    f.drag(-58.0f, false, /*ctrl=*/true);  // 348 degrees down, kept in the range
    EXPECT_FLOAT_EQ(f.value, -180.0f);
}

TEST(ChannelField, AClickAloneDoesNotJump) {
    Field f;
    f.value = 12.0f;
    const ImVec2 right_end(f.centre.x + 0.45f * kWidth, f.centre.y);  // near the field's right end
    f.frame(right_end, true);
    f.frame(right_end, true);
    f.frame(right_end, false);
    EXPECT_FLOAT_EQ(f.value, 12.0f);
}

TEST(ChannelField, TheWheelOverTheFieldNudgesIt) {
    Field f;
    f.frame(f.centre, false, 1.0f);
    EXPECT_NEAR(f.value, 5.0f, 1e-4f);
    f.frame(f.centre, false, -2.0f, /*shift=*/true);  // two fine notches down
    EXPECT_NEAR(f.value, 4.0f, 1e-4f);
    EXPECT_EQ(f.wheel_edits, 2);
    f.frame(ImVec2(5, 190), false, 1.0f);  // away from the field: nothing
    EXPECT_NEAR(f.value, 4.0f, 1e-4f);
}
