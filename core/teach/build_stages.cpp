#include "core/teach/build_stages.h"

#include <algorithm>

namespace rs {

namespace {

struct StageText {
    const char* name;
    const char* sentence;
    std::vector<std::string> types;  // module types built in it
};

// The order of the paper: the skeleton, then the torso outwards, then the controls over all.
const std::vector<StageText>& stage_texts() {
    static const std::vector<StageText> kStages = {
        {"Joints", "One joint per widget, each oriented with X along the bone and Y towards its fold, so a positive "
                   "rotation bends every limb the same way on both sides and mirrored poses are the same numbers.", {}},
        {"Spine", "The spine is a spline IK chain: a curve from the hips to the chest control, its joints spread along it "
                  "by arc length and stretching by C / C0, with an FK chain to blend to.", {"spine"}},
        {"Neck and head", "The neck is a short spline IK from the chest to the head; the head turns by FK and a space "
                          "switch keeps it following the chest, the body or the world.", {"neck"}},
        {"Arms", "Each arm gets an FK chain, a two-bone IK chain with a pole vector, stretch and an elbow lock, the "
                 "IK/FK blend into the deform joints, and twist joints that share the wrist's turn.", {"arm"}},
        {"Legs", "Each leg gets the same limb, IK by default, under a reverse foot whose pivots (heel, toe tip, banks, "
                 "ball) turn by driven keys from foot roll, so the foot peels off the ground.", {"leg", "frontLeg", "hindLeg"}},
        {"Hands", "The fingers get FK controls and driven keys on the hand's settings: curl, spread, cup and scrunch pose "
                  "all the fingers from one number each.", {"hand", "finger"}},
        {"Tail and other chains", "Tails, ears and other chains get FK controls, with curl and wave attributes that "
                                  "turn every joint by driven keys.", {"tail", "chain", "tentacle"}},
        {"Controls", "The root and body controls carry everything: the root places the character, the body moves the "
                     "torso about its pivot.", {"root"}},
        {"Skin weights", "The mesh is bound to the deform joints with automatic weights: heat diffused from each bone "
                         "over the surface, so each vertex follows the bones nearest it inside the body.", {}},
    };
    return kStages;
}

}  // namespace

std::vector<BuildStage> build_stages(const Rig& rig) {
    std::vector<BuildStage> out;
    std::vector<char> placed(rig.modules.size(), 0);
    const auto& texts = stage_texts();
    for (size_t s = 0; s < texts.size(); ++s) {
        BuildStage stage{texts[s].name, texts[s].sentence, {}, {}, {}, false};
        if (s == 0) {
            for (size_t j = 0; j < rig.skeleton.joints.size(); ++j) stage.joints.push_back(int(j));
        } else if (s + 1 == texts.size()) {
            stage.skin = true;
        } else {
            const bool last_modules = s + 2 == texts.size();  // "Controls" also takes any module type not named above
            for (size_t m = 0; m < rig.modules.size(); ++m) {
                const RigModule& mod = rig.modules[m];
                const auto& types = texts[s].types;
                const bool named = std::find(types.begin(), types.end(), mod.type) != types.end();
                if (placed[m] || !(named || last_modules)) continue;
                placed[m] = 1;
                stage.modules.push_back(int(m));
                stage.controls.insert(stage.controls.end(), mod.controls.begin(), mod.controls.end());
                for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
                    if (rig.skeleton.joints[j].module == mod.name) stage.joints.push_back(int(j));
            }
            if (stage.modules.empty()) continue;  // nothing of this kind in this rig
        }
        out.push_back(std::move(stage));
    }
    return out;
}

}  // namespace rs
