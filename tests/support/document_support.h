// Shared set-up for the document tests: a bundled sample opened and rigged, as the user gets it
// after Build Rig.
#pragma once
#include "core/document/document.h"

#include <memory>
#include <string>

namespace rs::test {

// The bundled sample (biped, quadruped) opened and rigged, its weights job stopped: the tests
// that use it pose and key, and need no weights.
std::unique_ptr<Document> rigged_sample(const std::string& sample = "biped");

}  // namespace rs::test
