#pragma once
// What several app tests share: how far a frame may differ from its golden, how long a background
// job may take, and scratch paths.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace fieldlens {

inline constexpr int kChannelTolerance = 8;  // llvmpipe is deterministic; this absorbs Mesa updates
inline constexpr double kMaxDifferingShare = 0.003;
inline constexpr int kWaitMs = 20000;  // a generous bound for a loaded machine; not a timing check

// A path in the temporary folder, unique to this process.
inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("fieldlens-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace fieldlens
