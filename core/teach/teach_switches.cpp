#include "core/teach/teach_switches.h"

namespace rs {

TeachEvaluation::TeachEvaluation(const Rig& rig, const TeachSwitches& switches) : switches_(switches) {
    options_.pole = switches.pole;
    options_.stretch = switches.stretch;
    options_.twist = switches.twist;
    options_.spline = switches.spline;
    if (!switches.foot_roll) {  // the foot roll is every IK foot's footRoll attribute (limb_build's reverse foot)
        muted_.assign(rig.attributes.size(), 0);
        for (size_t a = 0; a < rig.attributes.size(); ++a) muted_[a] = rig.attributes[a].name == "footRoll" ? 1 : 0;
    }
}

}  // namespace rs
