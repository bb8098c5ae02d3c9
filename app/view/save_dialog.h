#pragma once
// File > Save scene's logic, apart from ImGui: the file browser (file_browser.h) in a save
// mode. The user types a name (or clicks a listed file for its name) in the folder shown;
// Save adds the extension when the name lacks it, refuses what cannot be a file there, and
// asks before writing over a file that exists.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "app/view/file_browser.h"

namespace fieldlens::view {

struct SaveChoice {
  enum class Kind { Save, ConfirmOverwrite, Invalid };
  Kind kind = Kind::Invalid;
  std::filesystem::path path;  // Save and ConfirmOverwrite: where the file goes
  std::string problem;         // Invalid: why, ready to show
};

// `name`: a file name, or a path (relative ones are taken from `folder`). `extension`
// (".json") is added unless the name already ends with it.
SaveChoice choose_save_path(const std::filesystem::path& folder, std::string_view name, std::string_view extension);

// What the save dialog keeps between frames.
struct SaveDialogState {
  BrowserState browser;
  std::string name;                                // the name field
  std::optional<std::filesystem::path> overwrite;  // asking "overwrite?" for this file
  std::string problem;                             // why the last Save did not save
};

// Save (or Enter in the name field): the path to write now, or nothing, with the question
// (`overwrite`) or the `problem` set on `state`.
std::optional<std::filesystem::path> press_save(SaveDialogState& state, std::string_view extension);
// The answer to "overwrite?": yes gives the path, no goes back to the name field.
std::optional<std::filesystem::path> answer_overwrite(SaveDialogState& state, bool yes);
// A click on a listed entry: a folder is gone into, a file's name goes into the name field.
void click_entry(SaveDialogState& state, const BrowserEntry& entry);

}  // namespace fieldlens::view
