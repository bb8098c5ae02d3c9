// Marching squares against fields whose level sets are known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "model/contour_lines.h"

namespace model {
namespace {

Eigen::ArrayXXf sample(const GridSpec& spec, double (*f)(double, double)) {
  Eigen::ArrayXXf values(spec.rows, spec.columns);
  for (int c = 0; c < spec.columns; ++c)
    for (int r = 0; r < spec.rows; ++r) values(r, c) = static_cast<float>(f(spec.cell_x(c), spec.cell_y(r)));
  return values;
}

TEST(ContourLines, AFieldLinearInXGivesTheVerticalLineOfItsLevel) {
  const GridSpec spec{40, 20, -10, 10, -5, 5};
  const auto values = sample(spec, [](double x, double) { return 0.5 + 0.02 * x; });
  const auto segments = contour_segments(values, spec, 0.55);  // x = 2.5
  ASSERT_EQ(segments.size(), 19u);                             // one per cell row
  for (const ContourSegment& s : segments) {
    EXPECT_NEAR(s.a.x(), 2.5, 1e-5);
    EXPECT_NEAR(s.b.x(), 2.5, 1e-5);
    EXPECT_NEAR(std::abs(s.b.y() - s.a.y()), 0.5, 1e-9);
  }
}

TEST(ContourLines, ARadialFieldGivesPointsOnItsCircle) {
  const GridSpec spec{100, 100, -5, 5, -5, 5};
  const auto values = sample(spec, [](double x, double y) { return std::sqrt(x * x + y * y); });
  const auto segments = contour_segments(values, spec, 3.0);
  ASSERT_GT(segments.size(), 100u);
  for (const ContourSegment& s : segments) {
    EXPECT_NEAR(s.a.norm(), 3.0, 0.01);  // linear interpolation of a curved field: close, not exact
    EXPECT_NEAR(s.b.norm(), 3.0, 0.01);
  }
}

TEST(ContourLines, NoLineWhereTheFieldNeverReachesTheLevel) {
  const GridSpec spec{10, 10, 0, 1, 0, 1};
  const auto values = sample(spec, [](double x, double y) { return x + y; });
  EXPECT_TRUE(contour_segments(values, spec, 5.0).empty());
  EXPECT_TRUE(contour_segments(values, spec, -1.0).empty());
}

TEST(ContourLines, ASaddleCellIsCutByTwoSegments) {
  GridSpec spec{2, 2, 0, 2, 0, 2};
  Eigen::ArrayXXf values(2, 2);
  values << 1, 0,
            0, 1;  // corners (0,0) and (1,1) above 0.5
  const auto segments = contour_segments(values, spec, 0.5);
  ASSERT_EQ(segments.size(), 2u);
  for (const ContourSegment& s : segments) EXPECT_GT((s.a - s.b).norm(), 0.1);
}

}  // namespace
}  // namespace model
