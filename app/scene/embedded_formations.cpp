#include "app/scene/embedded_formations.h"

#include "app/embed/embedded_files.h"

namespace fieldlens::scene {
namespace {

std::string_view stem(std::string_view file_name) {
  const auto dot = file_name.rfind(".json");
  return dot == std::string_view::npos ? file_name : file_name.substr(0, dot);
}

}  // namespace

std::vector<std::string> embedded_formation_names() {
  std::vector<std::string> names;
  for (const auto& f : embedded::formations()) names.emplace_back(stem(f.name));
  return names;
}

model::Result<model::Formation> embedded_formation(std::string_view name) {
  for (const auto& f : embedded::formations())
    if (stem(f.name) == name) return model::parse_formation(f.bytes, f.name);
  std::string known;
  for (const std::string& n : embedded_formation_names()) known += (known.empty() ? "" : ", ") + n;
  return model::Error{"unknown formation '" + std::string(name) + "' (known: " + known + ")"};
}

}  // namespace fieldlens::scene
