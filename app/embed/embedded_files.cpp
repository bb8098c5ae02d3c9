#include "app/embed/embedded_files.h"

namespace fieldlens::embedded {

std::optional<std::string_view> find(std::span<const File> files, std::string_view name) {
  for (const File& f : files)
    if (f.name == name) return f.bytes;
  return std::nullopt;
}

}  // namespace fieldlens::embedded
