// Checking a template: every rule a template file must keep, each broken rule one InputError.
#pragma once
#include "core/widgets/widget_template.h"

namespace rs {

// Throws InputError (naming `file`) on the first problem: duplicate or empty names, a missing
// parent, a cycle, a mirror partner that is missing or not mutual, a side that disagrees with
// the name prefix, a left/right pair whose default positions (or parents, modules, pivot flags)
// are not mirror images, a centre widget off the centre line, a widget on top of its parent, a
// right widget in a part template. Every message names the offending widget.
void validate_template(const WidgetTemplate& t, const std::string& file);

}  // namespace rs
