#!/usr/bin/env bash
# Retakes the README's pictures in assets/readme/ from this checkout's build: the app's
# screenshots (1280x800, F12) driven under Xvfb with xdotool through the test hooks, each doing
# what its caption says, and the `rigstudio render` pictures with the captions' commands.
# Files are opened by paths relative to the checkout, so no absolute path shows in the status bar.
#   scripts/readme_shots.sh                 all of them
#   scripts/readme_shots.sh app app_pose    only these (names without .png)
# Look at every picture before committing it (a GUI step that timed out says so and exits 1).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${RIGSTUDIO_BINARY:-build/rigstudio}
[ -x "$BIN" ] || { echo "readme_shots: no $BIN (run scripts/setup.sh first)" >&2; exit 1; }
if [ -z "${DISPLAY:-}" ]; then  # a private X server, as scripts/test.sh uses
  exec xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" env LIBGL_ALWAYS_SOFTWARE=1 "$0" "$@"
fi
OUT=assets/readme
TMP=$(mktemp -d)
LOG=$TMP/app.log
APP_PID=
cleanup() {
  if [ -n "$APP_PID" ]; then kill "$APP_PID" 2>/dev/null || true; fi
  rm -rf "$TMP"
}
trap cleanup EXIT
fail() {  # the app's output kept for a look
  if [ -s "$LOG" ]; then
    cp "$LOG" /tmp/readme_shots_app.log
    echo "readme_shots: $* (the app's output: /tmp/readme_shots_app.log)" >&2
  else
    echo "readme_shots: $*" >&2
  fi
  exit 1
}

# ---- the app, as tests/support/gui_session.cpp drives it, in bash ----------------------------
start_app() {  # FILE: the app at 1280x800 with test hooks, its autosave and screenshots in TMP
  : >"$LOG"
  RIGSTUDIO_TEST_HOOKS=1 XDG_STATE_HOME=$TMP/state RIGSTUDIO_SCREENSHOT=$TMP/shot \
    "$BIN" "$1" --size 1280x800 >"$LOG" 2>&1 &
  APP_PID=$!
  wait_for "rigstudio: ready" 60
  WINDOW=$(xdotool search --sync --limit 1 --name RigStudio)
  xdotool windowfocus --sync "$WINDOW"
}
seen() { awk -v p="$1" 'index($0, p) == 1 { found = 1 } END { exit !found }' "$LOG"; }
wait_for() {  # PREFIX [SECONDS]: a line of the app's output starting with PREFIX
  local i
  for ((i = 0; i < ${2:-30} * 10; ++i)); do
    seen "$1" && return 0
    kill -0 "$APP_PID" 2>/dev/null || fail "the app exited before '$1'"
    sleep 0.1
  done
  fail "no '$1' within ${2:-30} s"
}
frame() { awk '$1 == "frame" { n = $2 } END { print n + 0 }' "$LOG"; }
wait_frames() {  # two more frames drawn: the input sent so far has been handled
  local until=$(($(frame) + 2)) i
  for ((i = 0; i < 300; ++i)); do
    [ "$(frame)" -ge "$until" ] && return 0
    sleep 0.1
  done
  fail "the app stopped drawing"
}
hook() {  # KEY: the latest "hook KEY x y" as "x y", rounded
  wait_frames
  awk -v p="hook $1 " 'index($0, p) == 1 { v = substr($0, length(p) + 1) } END { print v }' "$LOG" |
    awk '{ for (i = 1; i <= NF; ++i) printf "%d ", int($i + 0.5) }'
}
widget_at() {  # NAME: the widget's window position at the first frame
  awk -v n="$1" '$1 == "widget" && $2 == n { printf "%d %d", int($3 + 0.5), int($4 + 0.5); exit }' "$LOG"
}
press() { xdotool keydown "$1"; wait_frames; xdotool keyup "$1"; wait_frames; }
move() { xdotool mousemove --window "$WINDOW" "$1" "$2"; wait_frames; }
click() {  # X Y [MODIFIER]
  move "$1" "$2"
  [ -n "${3:-}" ] && xdotool keydown "$3"
  wait_frames; xdotool mousedown 1; wait_frames; xdotool mouseup 1; wait_frames
  [ -n "${3:-}" ] && xdotool keyup "$3"
  wait_frames
}
click_hook() {  # KEY [MODIFIER]
  local at
  at=$(hook "$1")
  [ -n "$at" ] || fail "no hook $1"
  # shellcheck disable=SC2086
  click $at ${2:-}
}
drag() {  # X Y DX DY [BUTTON]: the button (the left one unless given) held over ten moves
  local i button=${5:-1}
  move "$1" "$2"
  xdotool mousedown "$button"; wait_frames
  for ((i = 1; i <= 10; ++i)); do move $(($1 + $3 * i / 10)) $(($2 + $4 * i / 10)); done
  xdotool mouseup "$button"; wait_frames
}
type_text() { xdotool type --delay 60 -- "$1"; wait_frames; }
shot() {  # NAME: F12 with the cursor on empty grid (no hover name), saved as OUT/NAME.png
  move 940 760
  press F12
  wait_for "rigstudio: screenshot $TMP/shot1.png"
  cp "$TMP/shot1.png" "$OUT/$1.png"
  kill "$APP_PID" 2>/dev/null; wait "$APP_PID" 2>/dev/null || true
  APP_PID=
  echo "readme_shots: $OUT/$1.png"
}
build_rig() {  # B, then the background weights
  move 640 40
  press b
  wait_for "rigstudio: Built the rig"
  wait_for "rigstudio: Skin weights ready" 300
}

# ---- one function per picture, named as its file ---------------------------------------------
app() {  # the elbow dragged, its wrist and fingers following; the knee added with Shift+click
  start_app assets/samples/biped.glb
  local elbow knee
  elbow=$(widget_at L_elbow_wdg); knee=$(widget_at L_knee_wdg)
  # shellcheck disable=SC2086
  drag $elbow 20 30
  # shellcheck disable=SC2086
  click $knee shift
  shot app
}
app_fit() {  # the bundled quadruped as it opens: the Fit panel, the least sure widgets, rings
  start_app assets/samples/quadruped.glb
  shot app_fit
}
app_rig() {
  start_app assets/samples/biped.glb
  build_rig
  shot app_rig
}
app_pose() {  # the arm switched to IK by its IK box; foot roll dragged 42 px (25.2 degrees); W
  start_app assets/samples/biped.glb
  build_rig
  click_hook picker:L_armIk_ctrl
  wait_for "rigstudio: L_arm switched to IK"
  click_hook picker:L_legIk_ctrl
  wait_for "rigstudio: selected L_legIk_ctrl"
  # shellcheck disable=SC2046
  drag $(hook field:footRoll) 42 0
  move 640 40
  press w
  shot app_pose
}
app_export() {  # the left foot up 0.1, that pose saved to the library, File > Export (glTF, FBX)
  start_app assets/samples/biped.glb
  build_rig
  click_hook picker:L_legIk_ctrl
  wait_for "rigstudio: selected L_legIk_ctrl"
  click_hook field:TranslateY ctrl
  type_text 0.1
  press Return
  move 640 40
  press w
  click_hook field:PoseName
  type_text step
  click_hook button:SavePose
  wait_for "rigstudio: Saved pose 'step' to the library"
  click_hook menu:File
  click_hook menu:ExportglTF
  hook button:Export >/dev/null
  shot app_export
}
foot_keyed_on_frame_1() {  # the biped rigged, its left foot's IK control picked and keyed with S on frame 1
  start_app assets/samples/biped.glb
  build_rig
  click_hook picker:L_legIk_ctrl
  wait_for "rigstudio: selected L_legIk_ctrl"
  move 640 40
  press s
  wait_for "rigstudio: Keyed 1 control(s) at frame 1"
}
app_anim() {  # the left foot keyed on frame 1 and, raised 0.15, on 24; the ruler clicked at frame 12
  foot_keyed_on_frame_1
  local x0 y x1
  read -r x0 y x1 <<<"$(hook timeline)"
  click "$x1" "$y"
  click_hook field:TranslateY ctrl
  type_text 0.15
  press Return
  move 640 40
  press s
  wait_for "rigstudio: Keyed 1 control(s) at frame 24"
  click $((x0 + (x1 - x0) * 11 / 23)) "$y"
  move 640 40
  press w
  shot app_anim
}
app_clips() {  # the foot keyed on frame 1; the clip combo: "clip" renamed "walk", duplicated, renaming the copy "walk" refused
  foot_keyed_on_frame_1
  click_hook combo:Clip
  click_hook field:ClipName
  type_text walk
  click_hook button:RenameClip
  wait_for "rigstudio: Renamed the clip 'clip' to 'walk'"
  click_hook button:DuplicateClip
  wait_for "rigstudio: Duplicated the clip 'walk' as 'walk copy'"
  click_hook field:ClipName
  type_text walk
  click_hook button:RenameClip
  wait_for "rigstudio: Clip name: there is already a clip named 'walk'"
  shot app_clips
}
app_curve() {  # the left foot smooth-keyed at rest on 1 and 24 and raised 0.15 on 12; Translate Y's curve, its frame-12 dot dragged up 40 px; Rows expanded
  foot_keyed_on_frame_1
  local x0 y x1
  read -r x0 y x1 <<<"$(hook timeline)"
  click "$x1" "$y"
  move 640 40
  press s
  wait_for "rigstudio: Keyed 1 control(s) at frame 24"
  click $((x0 + (x1 - x0) * 11 / 23)) "$y"
  click_hook field:TranslateY ctrl
  type_text 0.15
  press Return
  move 640 40
  press s
  wait_for "rigstudio: Keyed 1 control(s) at frame 12"
  click_hook button:Rows
  local fx fy
  read -r fx fy <<<"$(hook field:TranslateY)"
  move "$fx" "$fy"
  xdotool mousedown 3; wait_frames; xdotool mouseup 3; wait_frames
  click_hook menu:ShowCurve
  local dots
  read -r -a dots <<<"$(hook curve-keys)"
  [ "${#dots[@]}" -eq 6 ] || fail "the curve view shows no three keys"
  drag "${dots[2]}" "${dots[3]}" 0 -40
  wait_for "rigstudio: Key L_legIk_ctrl.translateY at frame 12"
  click_hook button:FrameAll
  shot app_curve
}
app_textured() {  # CesiumMan from ../shared with its texture, x-ray off, both arms turned in the channel box
  [ -f ../shared/assets/CesiumMan.glb ] || { echo "readme_shots: app_textured needs ../shared/assets (kept as it is)"; return 0; }
  start_app ../shared/assets/CesiumMan.glb
  build_rig
  press x
  click_hook picker:R_shoulderFk_ctrl
  wait_for "rigstudio: selected R_shoulderFk_ctrl"
  click_hook field:RotateZ ctrl
  type_text 30
  press Return
  click_hook picker:L_shoulderFk_ctrl
  wait_for "rigstudio: selected L_shoulderFk_ctrl"
  click_hook field:RotateZ ctrl
  type_text -70
  press Return
  shot app_textured
}
app_teach() {  # the left foot's IK control raised 60 px with the W manipulator, T: Explain and its overlay
  start_app assets/samples/biped.glb
  build_rig
  # The view panned right (middle drag), so the Explain window, which opens at the viewport's
  # top left, does not cover the left leg.
  drag 800 600 150 0 2
  click_hook picker:L_legIk_ctrl
  wait_for "rigstudio: selected L_legIk_ctrl"
  move 640 40
  press t
  press w
  local at
  at=$(hook "manipulator translate" | awk '{ print $3, $4 }')
  [ -n "$at" ] || fail "no translate manipulator"
  # shellcheck disable=SC2086
  drag $at 0 -60
  shot app_teach
}
app_teach_graph() {  # the same, with the rig graph (G) showing the foot's path
  start_app assets/samples/biped.glb
  build_rig
  # The view panned up and right, and one wheel step out, so the left leg shows between the
  # Explain window and the rig graph.
  drag 800 600 170 -200 2
  move 840 300
  xdotool click 5; wait_frames
  click_hook picker:L_legIk_ctrl
  wait_for "rigstudio: selected L_legIk_ctrl"
  move 640 40
  press t
  press g
  hook graph:L_knee_jnt >/dev/null
  shot app_teach_graph
}

# ---- the command line's pictures ---------------------------------------------------------------
render() { "$BIN" render "$@"; }
quadruped() { render assets/samples/quadruped.glb --size 960x600 --view persp --out "$OUT/quadruped.png"; }
quadruped_rig() { render assets/samples/quadruped.glb --rig --size 960x600 --view persp --out "$OUT/quadruped_rig.png"; }
biped_posed() {  # arms lowered, a step (left foot forward, right back), the chest turned
  cat >"$TMP/pose.json" <<'EOF'
{"controls": {
  "L_shoulderFk_ctrl": {"rotate": [0, 0, 45]},
  "R_shoulderFk_ctrl": {"rotate": [0, 0, 45]},
  "L_legIk_ctrl": {"translate": [0, 0.05, 0.15]},
  "R_legIk_ctrl": {"translate": [0, 0, -0.12]},
  "C_chest_ctrl": {"rotate": [0, 15, 0]}
}}
EOF
  render assets/samples/biped.glb --pose "$TMP/pose.json" --size 700x700 --view persp --out "$OUT/biped_posed.png"
}

hock_spring() {  # the quadruped's left hind paw lifted, the hock rigid on the paw (0%) and sprung (the default 100%)
  for w in 0 100; do
    cat >"$TMP/hock.json" <<EOF
{"controls": {"L_hindLegIk_ctrl": {"translate": [0, 0.22, 0.08], "attributes": {"hockSpring": $w}}}}
EOF
    render assets/samples/quadruped.glb --pose "$TMP/hock.json" --rig --view side --size 640x480 --out "$OUT/hock_spring_$w.png"
  done
}

teach_arm() {  # the left arm in IK, stretch on, its IK control pulled past its reach
  cat >"$TMP/arm.json" <<'EOF'
{"controls": {
  "L_armSettings_ctrl": {"attributes": {"ikFk": 100, "stretch": 1}},
  "L_armIk_ctrl": {"translate": [0.5, -0.15, 0.1]}
}}
EOF
  render assets/samples/biped.glb --pose "$TMP/arm.json" --explain L_armIk_ctrl --view front --size 960x600 \
    --out "$OUT/teach_arm.png"
}
teach_hand() {  # the left hand's curl at 60 and spread at 25: their driven curves plotted, the fingers ringed
  cat >"$TMP/hand.json" <<'EOF'
{"controls": {"L_hand_ctrl": {"attributes": {"curl": 60, "spread": 25}}}}
EOF
  render assets/samples/biped.glb --pose "$TMP/hand.json" --explain L_hand_ctrl --view front --size 960x600 \
    --out "$OUT/teach_hand.png"
}

ALL=(app app_fit app_rig app_pose app_export app_anim app_clips app_curve app_textured app_teach app_teach_graph quadruped quadruped_rig biped_posed
  hock_spring teach_arm teach_hand)
for name in "${@:-${ALL[@]}}"; do
  [[ " ${ALL[*]} " == *" $name "* ]] || fail "no picture '$name' (one of: ${ALL[*]})"
  "$name"
done
