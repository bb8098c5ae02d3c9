#include "app/view/save_dialog.h"

#include <system_error>

namespace fieldlens::view {

SaveChoice choose_save_path(const std::filesystem::path& folder, std::string_view name, std::string_view extension) {
  namespace fs = std::filesystem;
  SaveChoice c;
  if (name.empty()) {
    c.problem = "type a file name";
    return c;
  }
  fs::path path = fs::path(name).is_absolute() ? fs::path(name) : folder / fs::path(name);
  if (!path.has_filename()) {
    c.problem = path.string() + " names a folder: type a file name";
    return c;
  }
  if (!path.filename().string().ends_with(extension)) path += std::string(extension);
  std::error_code ec;
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    c.problem = "no folder " + parent.string();
    return c;
  }
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) {
    c.problem = path.string() + " is a folder";
    return c;
  }
  c.path = path;
  c.kind = fs::exists(st) ? SaveChoice::Kind::ConfirmOverwrite : SaveChoice::Kind::Save;
  return c;
}

std::optional<std::filesystem::path> press_save(SaveDialogState& state, std::string_view extension) {
  const SaveChoice c = choose_save_path(state.browser.folder, state.name, extension);
  state.problem = c.problem;
  state.overwrite.reset();
  if (c.kind == SaveChoice::Kind::ConfirmOverwrite) state.overwrite = c.path;
  if (c.kind != SaveChoice::Kind::Save) return std::nullopt;
  return c.path;
}

std::optional<std::filesystem::path> answer_overwrite(SaveDialogState& state, bool yes) {
  std::optional<std::filesystem::path> path;
  if (yes) path = state.overwrite;
  state.overwrite.reset();
  return path;
}

void click_entry(SaveDialogState& state, const BrowserEntry& entry) {
  state.overwrite.reset();
  state.problem.clear();
  if (entry.folder) {
    state.browser.folder /= entry.name;
    state.browser.stale = true;
  } else {
    state.name = entry.name;
  }
}

}  // namespace fieldlens::view
