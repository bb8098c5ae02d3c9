#pragma once
// The heatmap's fields as the settings, the View menu and the Model parameters panel name them.
#include <array>
#include <optional>
#include <string_view>

#include "app/view/overlay_options.h"

namespace fieldlens::view {

struct HeatmapFieldName {
  HeatmapField field;
  std::string_view key;    // in the settings file
  std::string_view label;  // in the menus
};
inline constexpr std::array<HeatmapFieldName, 3> kHeatmapFields = {{
    {HeatmapField::ShootingSuccess, "shooting", "S (shooter)"},
    {HeatmapField::Defensive, "defensive", "D (defenders)"},
    {HeatmapField::Xg, "xg", "xG (fitted)"},
}};

inline std::string_view heatmap_field_key(HeatmapField field) {
  for (const HeatmapFieldName& f : kHeatmapFields)
    if (f.field == field) return f.key;
  return kHeatmapFields[0].key;
}
inline std::optional<HeatmapField> heatmap_field_from_key(std::string_view key) {
  for (const HeatmapFieldName& f : kHeatmapFields)
    if (f.key == key) return f.field;
  return std::nullopt;
}

}  // namespace fieldlens::view
