#pragma once
// Opening a game for the views: a log file, or the bundled sample (embedded bytes).
#include <memory>
#include <string>

#include "monitor/rcg_reader.h"

namespace fieldlens::view {

// The sample excerpt from assets/sample/ (game1, cycles 1000-1200, a goal at 1138).
monitor::LoadResult load_sample();
std::string sample_name();

// "cycles 1000..1200 (251 shows)" for messages.
std::string describe_range(const monitor::Timeline& timeline);

}  // namespace fieldlens::view
