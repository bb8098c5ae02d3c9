#include "golden_check.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "test_support.h"

namespace fieldlens {

void check_golden(const std::string& name, const headless::Image& actual, WhenAbsent absent) {
  const std::filesystem::path golden = std::filesystem::path(FIELDLENS_GOLDEN_DIR) / (name + ".png");
  std::string error;
  const char* update = std::getenv("FIELDLENS_UPDATE_GOLDENS");
  if ((update && std::string(update) == "1") || (absent == WhenAbsent::Write && !std::filesystem::exists(golden))) {
    ASSERT_TRUE(headless::write_png(golden.string(), actual, error)) << error;
    std::printf("wrote %s\n", golden.c_str());
    return;
  }
  headless::Image expected;
  ASSERT_TRUE(headless::read_png(golden.string(), expected, error))
      << error << " (regenerate with FIELDLENS_UPDATE_GOLDENS=1)";
  const headless::ImageDiff diff = headless::compare_images(expected, actual, kChannelTolerance);
  const long allowed = static_cast<long>(kMaxDifferingShare * actual.width * actual.height);
  if (diff.differing > allowed) {
    const std::filesystem::path dir = FIELDLENS_TEST_OUTPUT_DIR;
    const std::string actual_path = (dir / (name + ".actual.png")).string();
    const std::string diff_path = (dir / (name + ".diff.png")).string();
    headless::write_png(actual_path, actual, error);
    if (!diff.visual.empty()) headless::write_png(diff_path, diff.visual, error);
    FAIL() << name << ": " << diff.differing << " pixels differ by more than " << kChannelTolerance
           << " (allowed " << allowed << ", max channel diff " << diff.max_channel_diff << ")\n  golden: "
           << golden.string() << "\n  actual: " << actual_path << "\n  diff:   " << diff_path;
  }
}

}  // namespace fieldlens
