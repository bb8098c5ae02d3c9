#pragma once
// The heatmap's contour lines: the same field's values (HeatmapValues) on a grid of their own,
// marched at each level (model/contour_lines.h). Recomputed only when the inputs or the
// levels change, like the texture.
#include <optional>
#include <vector>

#include "app/render/heatmap_contour_paths.h"
#include "app/render/heatmap_inputs.h"
#include "app/render/heatmap_values.h"
#include "model/contour_lines.h"

namespace fieldlens::render {

struct ContourLine {
  double level = 0;
  bool shoot_threshold = false;  // the model's shoot threshold (S only): always drawn
  std::vector<model::ContourSegment> segments;
  std::vector<ContourPath> paths;  // the same segments joined end to end (join_contour_segments)
};

class HeatmapContours {
 public:
  // `threshold`: the shoot threshold, added to the levels for a Shooting_Success heatmap
  // (not for D or xG: the rule is the model's, for S).
  // Returns true when it recomputed.
  bool update(const HeatmapInputs& inputs, const std::vector<double>& levels, double threshold);
  const std::vector<ContourLine>& lines() const { return lines_; }

 private:
  std::optional<HeatmapInputs> last_inputs_;
  std::vector<double> last_levels_;
  double last_threshold_ = -1;
  std::vector<ContourLine> lines_;
  HeatmapValues values_;
};

// Metres per cell of the contours' grid: the heatmap's texel, but at least 0.25 m (finer
// adds segments, not accuracy a viewer can see). While playing (the heatmap at
// kHeatmapCellPlaying) the lines are re-marched every show and llvmpipe pays per segment:
// kContourCellPlaying then, refined with the texture as soon as it is paused.
inline constexpr double kContourCellMin = 0.25;
inline constexpr double kContourCellPlaying = 0.8;
// While playing the layer draws the joined paths, each thinned to within this many screen
// pixels of its points (simplify_contour_path) and drawn as one polyline: a fraction of the
// segments' triangles. Paused, the segments themselves (the cached frame's exact lines).
inline constexpr double kContourThinningPlayingPx = 0.5;
// The grid the contours of `inputs` are marched on.
double contour_cell(const HeatmapInputs& inputs);

}  // namespace fieldlens::render
