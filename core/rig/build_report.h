// The JSON report of a rig build, for scripts: template, joints, controls with their
// attributes, modules, the guide checks, notes and timings per stage.
#pragma once
#include "core/base/json_util.h"
#include "core/rig/build_rig.h"
#include "core/rig/guide_checks.h"

#include <string>
#include <vector>

namespace rs {

json build_report_json(const std::string& template_name, const BuildResult& result, const std::vector<GuideIssue>& checks,
                       const std::map<std::string, double>& timings_ms);

}  // namespace rs
