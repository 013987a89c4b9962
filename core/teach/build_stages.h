// Build playback (issue #14): the one-click build told stage by stage, each with one sentence
// on what it does and why: the joints and their orientation, spine, neck and head, arms, legs,
// hands, tail (and other chains), the controls that carry the whole character, skin weights.
// A stage names the joints and controls it adds; stage k shows everything of stages 0..k.
#pragma once
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

struct BuildStage {
    std::string name;      // "Arms"
    std::string sentence;  // what it does and why
    std::vector<int> modules;   // indices into Rig::modules built in this stage
    std::vector<int> controls;  // the controls it adds (each control in exactly one stage)
    std::vector<int> joints;    // the skeleton joints it rigs (the first stage: all of them, unrigged)
    bool skin = false;          // the skin weights stage
};

// The stages of this rig, in build order; stages with nothing to show for this rig (no tail on
// a biped) are left out, so every stage changes something.
std::vector<BuildStage> build_stages(const Rig& rig);

}  // namespace rs
