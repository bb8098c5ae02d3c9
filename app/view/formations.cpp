#include "app/view/formations.h"

#include "app/embed/embedded_files.h"

namespace fieldlens::view {
namespace {

std::string_view stem(std::string_view file_name) {
  const auto dot = file_name.rfind(".json");
  return dot == std::string_view::npos ? file_name : file_name.substr(0, dot);
}

struct Parsed {
  std::string name;
  model::Result<model::Formation> formation;
};

// Every embedded file, in the embedded order, parsed on first use.
const std::vector<Parsed>& parsed() {
  static const std::vector<Parsed> all = [] {
    std::vector<Parsed> out;
    for (const auto& f : embedded::formations())
      out.push_back({std::string(stem(f.name)), model::parse_formation(f.bytes, f.name)});
    return out;
  }();
  return all;
}

}  // namespace

std::vector<std::string> embedded_formation_names() {
  std::vector<std::string> names;
  for (const Parsed& p : parsed()) names.push_back(p.name);
  return names;
}

model::Result<model::Formation> embedded_formation(std::string_view name) {
  for (const Parsed& p : parsed())
    if (p.name == name) return p.formation;
  std::string known;
  for (const std::string& n : embedded_formation_names()) known += (known.empty() ? "" : ", ") + n;
  return model::Error{"unknown formation '" + std::string(name) + "' (known: " + known + ")"};
}

const std::optional<model::Formation>& default_formation() {
  static const std::optional<model::Formation> formation = []() -> std::optional<model::Formation> {
    for (const Parsed& p : parsed())
      if (p.formation) return p.formation.value();
    return std::nullopt;
  }();
  return formation;
}

const std::array<model::Formation, 2>* formations_for(const ViewState& view) {
  if (view.formations) return &*view.formations;
  static const std::optional<std::array<model::Formation, 2>> both =
      default_formation() ? std::optional(std::array<model::Formation, 2>{*default_formation(), *default_formation()})
                          : std::nullopt;
  return both ? &*both : nullptr;
}

}  // namespace fieldlens::view
