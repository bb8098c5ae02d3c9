#pragma once
// The formations compiled in from assets/formations/, by name ("4-4-2", "4-3-3").
#include <string>
#include <string_view>
#include <vector>

#include "model/formation.h"
#include "model/result.h"

namespace fieldlens::scene {

// Parsed once; an unknown name gives an error listing the known ones.
model::Result<model::Formation> embedded_formation(std::string_view name);
std::vector<std::string> embedded_formation_names();

}  // namespace fieldlens::scene
