// `rigstudio render FILE --clip NAME --frame N --out IMAGE.png` and `--clip NAME --frames A:B
// --out DIR`: frames of an animation clip drawn off-screen (the rig's mesh skinned on the GPU
// into the clip's pose at each frame, the controls without keys in the project's pose), for a
// preview. DIR gets frame_NNNN.png per frame (NNNN the frame number, four digits).
#pragma once
#include "app/args.h"

namespace rs {

int render_clip_frames(const Args& args);

}  // namespace rs
