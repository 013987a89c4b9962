// A channel-box number that drags finely and nudges with the wheel (issue #17, item 4). The old
// slider jumped to the clicked spot and spread -180..180 over 150 px; here a drag over the
// field's width covers a quarter of a bounded range (90 degrees of foot roll), Shift drags ten
// times finer, Ctrl ten times coarser, and the wheel over the field nudges by a step (Shift and
// Ctrl alike). A bar behind the number shows where the value sits in its range. Ctrl+click
// (or a double click) types a value, as before.
#pragma once

namespace rs {

constexpr float kRangePerFieldWidth = 0.25f;  // the share of a bounded range one field width drags over

// Per pixel of drag: a quarter of (max - min) over `width` pixels.
float range_drag_speed(float min, float max, float width);
// The speed or step actually used: a tenth with Shift, ten times with Ctrl.
float modified_step(float base, bool shift, bool ctrl);
// The value after `notches` of the wheel (up is positive), kept in [min, max] when min < max.
float wheel_nudged(float value, float notches, float step, float min, float max);

struct FieldEdit {
    bool changed = false;  // the value changed this frame
    bool wheel = false;    // by the wheel (a step of its own), not by a drag or typing
};

// The ImGui item. `min` < `max` bounds it; min == max leaves it unbounded (translate, rotate).
// `speed` is per pixel and `wheel_step` per notch, before Shift and Ctrl.
FieldEdit channel_field(const char* label, float* value, float min, float max, float speed, float wheel_step,
                        const char* format);

}  // namespace rs
