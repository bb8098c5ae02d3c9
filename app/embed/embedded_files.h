#pragma once
// Files compiled into the binary at build time (shaders/, assets/sample/, assets/formations/,
// assets/xg/).
#include <optional>
#include <span>
#include <string_view>

namespace fieldlens::embedded {

struct File {
  std::string_view name;   // base name, e.g. "heatmap.frag"
  std::string_view bytes;  // the file's bytes; bytes.data()[bytes.size()] is a NUL
};

std::span<const File> shaders();
std::span<const File> samples();
std::span<const File> formations();
std::span<const File> xg_models();  // assets/xg/*.json: fitted xG models (analyse)

// The file called `name` in `files`, if any.
std::optional<std::string_view> find(std::span<const File> files, std::string_view name);

}  // namespace fieldlens::embedded
