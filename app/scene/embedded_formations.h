#pragma once
// The formations compiled in from assets/formations/, by name ("4-4-2", "4-3-3"), as the
// scene files name them; parsed once in app/view/formations.h.
#include "app/view/formations.h"

namespace fieldlens::scene {

using view::embedded_formation;
using view::embedded_formation_names;

}  // namespace fieldlens::scene
