#include "agentlog/agent_files.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <filesystem>
#include <map>
#include <thread>

#include "agentlog/agent_frame.h"

namespace agentlog {

std::optional<AgentFileName> parse_agent_file_name(const std::string& file_name) {
  std::string_view name = file_name;
  if (name.ends_with(".gz")) name.remove_suffix(3);
  AgentFileName out;
  if (name.ends_with(".log")) {
    name.remove_suffix(4);
  } else if (name.ends_with(".dcl")) {
    name.remove_suffix(4);
    out.dcl = true;
  } else {
    return std::nullopt;
  }
  const auto dash = name.rfind('-');
  if (dash == std::string_view::npos || dash == 0) return std::nullopt;
  const std::string_view number = name.substr(dash + 1);
  if (number == "coach") {
    out.unum = kCoachNumber;
  } else {
    const auto [p, ec] = std::from_chars(number.data(), number.data() + number.size(), out.unum);
    if (ec != std::errc() || p != number.data() + number.size() || out.unum < 1 || out.unum > 11) return std::nullopt;
  }
  out.team = std::string(name.substr(0, dash));
  return out;
}

std::vector<AgentFiles> find_agent_files(const std::vector<std::string>& paths, std::vector<std::string>& ignored) {
  namespace fs = std::filesystem;
  std::map<std::pair<std::string, int>, AgentFiles> found;
  auto take = [&](const fs::path& file) {
    const auto parsed = parse_agent_file_name(file.filename().string());
    if (!parsed) {
      ignored.push_back(file.string());
      return;
    }
    AgentFiles& entry = found[{parsed->team, parsed->unum}];
    entry.team = parsed->team;
    entry.unum = parsed->unum;
    std::string& slot = parsed->dcl ? entry.dcl_path : entry.log_path;
    // A plain file wins over its .gz (the newer one of a live run is the plain one).
    if (slot.empty() || slot.ends_with(".gz")) slot = file.string();
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      for (const auto& item : fs::directory_iterator(path, ec))
        if (item.is_regular_file(ec)) take(item.path());
    } else {
      take(path);
    }
  }
  std::vector<AgentFiles> out;
  for (auto& [key, files] : found) out.push_back(std::move(files));
  return out;
}

std::vector<std::unique_ptr<DebugLog>> open_logs(const std::vector<std::string>& paths, unsigned threads) {
  std::vector<std::unique_ptr<DebugLog>> logs(paths.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, paths.size())));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < paths.size();)
      logs[i] = std::make_unique<DebugLog>(DebugLog::open(paths[i]));
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  return logs;
}

std::optional<model::Side> side_from_dcl(const DclFile& dcl) {
  std::size_t tried = 0;
  for (const DclRecord& record : dcl.records()) {
    if (++tried > 50) break;
    // Cheap: the self token is near the start; parse the record only if it has one.
    if (dcl.text(record).find("(s ") == std::string_view::npos) continue;
    if (const auto side = side_of(dcl.decode(record))) return side;
  }
  return std::nullopt;
}

}  // namespace agentlog
