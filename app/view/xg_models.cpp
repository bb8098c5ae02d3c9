#include "app/view/xg_models.h"

#include <fstream>
#include <sstream>

#include "app/embed/embedded_files.h"

namespace fieldlens::view {

const model::XgModel* bundled_xg_model() {
  static const std::optional<model::XgModel> model = [] {
    const auto text = embedded::find(embedded::xg_models(), "default.json");
    return text ? model::parse_xg_model(*text) : std::nullopt;
  }();
  return model ? &*model : nullptr;
}

std::optional<model::XgModel> read_xg_model(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in) {
    error = path + ": cannot read it";
    return std::nullopt;
  }
  std::string why;
  auto model = model::parse_xg_model(text.str(), &why);
  if (!model) error = path + ": " + why;
  return model;
}

const model::XgModel* xg_model_for(const DrawnView& view) {
  return view.xg_model ? &*view.xg_model : bundled_xg_model();
}

}  // namespace fieldlens::view
