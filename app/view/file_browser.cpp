#include "app/view/file_browser.h"

#include <algorithm>
#include <system_error>

#include "agentlog/agent_files.h"

namespace fieldlens::view {
namespace {

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

}  // namespace

bool filter_takes(FileFilter filter, std::string_view name) {
  switch (filter) {
    case FileFilter::GameLogs: return ends_with(name, ".rcg") || ends_with(name, ".rcg.gz");
    case FileFilter::Scenes: return ends_with(name, ".json");
    case FileFilter::Any: return true;
    case FileFilter::AgentLogs: return agentlog::parse_agent_file_name(std::string(name)).has_value();
  }
  return false;
}

FolderListing list_folder(const std::filesystem::path& folder, FileFilter filter, bool show_hidden) {
  FolderListing out;
  out.folder = folder;
  std::error_code ec;
  std::filesystem::directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = "cannot read " + folder.string() + ": " + ec.message();
    return out;
  }
  for (const std::filesystem::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) {
      out.error = "stopped reading " + folder.string() + ": " + ec.message();
      break;
    }
    std::string name = it->path().filename().string();
    if (!show_hidden && !name.empty() && name[0] == '.') continue;
    std::error_code type_ec;
    const bool is_folder = it->is_directory(type_ec);  // follows links, as opening does
    if (!is_folder && !filter_takes(filter, name)) continue;
    out.entries.push_back({std::move(name), is_folder});
  }
  std::sort(out.entries.begin(), out.entries.end(), [](const BrowserEntry& a, const BrowserEntry& b) {
    return a.folder != b.folder ? a.folder : a.name < b.name;
  });
  return out;
}

std::filesystem::path parent_folder(const std::filesystem::path& folder) {
  const std::filesystem::path clean = folder.lexically_normal();
  if (clean.has_relative_path() && !clean.has_filename()) return clean.parent_path().parent_path();  // "a/b/"
  const std::filesystem::path up = clean.parent_path();
  return up.empty() ? clean : up;
}

std::vector<std::string> recent_folders(const std::vector<std::string>& recent_files, std::size_t limit) {
  std::vector<std::string> out;
  for (const std::string& file : recent_files) {
    const std::string folder = std::filesystem::path(file).parent_path().string();
    if (folder.empty() || std::find(out.begin(), out.end(), folder) != out.end()) continue;
    out.push_back(folder);
    if (out.size() >= limit) break;
  }
  return out;
}

}  // namespace fieldlens::view
