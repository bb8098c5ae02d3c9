#include "app/view/game_loading.h"

#include "app/embed/embedded_files.h"

namespace fieldlens::view {

monitor::LoadResult load_sample() {
  const auto samples = embedded::samples();
  if (samples.empty()) {
    monitor::LoadResult result;
    result.timeline = std::make_shared<monitor::Timeline>();
    result.error = monitor::LoadError{0, 0, "no sample game was embedded (assets/sample/ is empty)"};
    return result;
  }
  return monitor::load_rcg_bytes(samples.front().bytes);
}

std::string sample_name() {
  const auto samples = embedded::samples();
  return samples.empty() ? "sample" : "sample " + std::string(samples.front().name);
}

std::string describe_range(const monitor::Timeline& timeline) {
  if (timeline.empty()) return "no shows";
  return "cycles " + std::to_string(timeline.key(0).cycle) + ".." +
         std::to_string(timeline.key(timeline.size() - 1).cycle) + " (" + std::to_string(timeline.size()) +
         " shows)";
}

}  // namespace fieldlens::view
