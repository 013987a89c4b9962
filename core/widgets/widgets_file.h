// The placed widgets as plain JSON, for scripts and other tools:
// {"template": NAME, "widgets": [{"name", "parent", "side", "position": [x, y, z]}]}
#pragma once
#include "core/widgets/widget_set.h"

#include <string>

namespace rs {

std::string widgets_to_json(const WidgetSet& set, const std::string& template_name);
void save_widgets_file(const WidgetSet& set, const std::string& template_name, const std::string& path);

// Takes positions by name from a widgets file. A name the set does not have is an error naming
// it; widgets the file leaves out keep their positions. Mirroring is not applied: the file is
// taken as it is.
void apply_widgets_file(WidgetSet& set, const std::string& path);

}  // namespace rs
