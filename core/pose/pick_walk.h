// Pick-walk: the arrow keys move the selection from control to control, as in Maya.
//
//   Up     the control's pick parent (RigControl::pick_parent); the root stays.
//   Down   the child that continues the chain. The children are the controls whose pick
//          parent is this one; on the control's own side first, then by (1) same module and
//          not a leaf, (2) not a leaf, (3) same module, (4) any, where a leaf has no child on
//          its own side; then nearest in rest position; then build order. So root -> body ->
//          spine FK, chest -> neck (not a clavicle), clavicle -> shoulder FK -> elbow FK ->
//          wrist FK -> hand, hip FK -> knee FK.
//   Left / Right
//          - a sided control whose pick parent is in its own module and which has siblings
//            of its own kind there (the fingers under the hand control) cycles through those
//            siblings in build order (the template's anatomical order: thumb, index, ...);
//            Right is the next one, Left the previous one, wrapping around;
//          - any other sided control (a limb's IK, pole, settings, clavicle and FK controls,
//            the hand; single-child chain links such as the elbow FK) goes to its mirror
//            partner, L_armIk_ctrl <-> R_armIk_ctrl, with either key;
//          - a centre control cycles through the centre controls sharing its pick parent
//            (hips, chest, spine FK under the body) in build order.
//   A walk with nowhere to go returns the control itself, so the selection never empties.
//
// The table is computed once per built rig; a key press is one array read.
#pragma once
#include "core/rig/rig.h"

#include <array>
#include <vector>

namespace rs {

enum class WalkDirection { Up, Down, Left, Right };

struct PickWalkTable {
    std::vector<std::array<int, 4>> next;  // per control, indexed by WalkDirection
};

PickWalkTable make_pick_walk_table(const Rig& rig);

// The control reached from `control` (-1 when `control` is not a control of the table).
int pick_walk(const PickWalkTable& table, int control, WalkDirection dir);

// Convenience for one-off queries and tests: builds the table each call.
int pick_walk(const Rig& rig, int control, WalkDirection dir);

}  // namespace rs
