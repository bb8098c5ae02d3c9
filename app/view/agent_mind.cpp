#include "app/view/agent_mind.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <thread>

#include "agentlog/agent_files.h"
#include "agentlog/agent_frame.h"
#include "agentlog/dcl_view_source.h"

namespace fieldlens::view {
namespace {

using agentlog::AgentFiles;

struct Opened {
  std::unique_ptr<agentlog::DebugLog> log;
  std::shared_ptr<const agentlog::DclFile> dcl;
};

// Each player's files opened on a pool of threads (the logs are indexed as they open).
std::vector<Opened> open_all(const std::vector<AgentFiles>& files, AgentLoadProgress* progress, unsigned threads) {
  std::vector<Opened> opened(files.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, files.size())));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < files.size();) {
      if (!files[i].log_path.empty())
        opened[i].log = std::make_unique<agentlog::DebugLog>(agentlog::DebugLog::open(files[i].log_path));
      if (!files[i].dcl_path.empty())
        opened[i].dcl = std::make_shared<const agentlog::DclFile>(agentlog::DclFile::open(files[i].dcl_path));
      if (progress) ++progress->done;
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  return opened;
}

// Team name -> side: the game's names, then the .dcl self tokens, then the side left free.
std::map<std::string, model::Side> team_sides(const std::vector<AgentFiles>& files, const std::vector<Opened>& opened,
                                              const std::array<std::string, 2>& teams) {
  std::map<std::string, model::Side> sides;
  for (const model::Side side : {model::Side::Left, model::Side::Right})
    if (const std::string& name = teams[static_cast<std::size_t>(model::side_index(side))]; !name.empty())
      sides[name] = side;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (sides.contains(files[i].team) || !opened[i].dcl) continue;
    if (const auto side = agentlog::side_from_dcl(*opened[i].dcl)) sides[files[i].team] = *side;
  }
  for (const AgentFiles& f : files) {
    if (sides.contains(f.team)) continue;
    bool taken[2] = {false, false};
    for (const auto& [team, side] : sides) taken[model::side_index(side)] = true;
    if (taken[0] != taken[1]) sides[f.team] = taken[0] ? model::Side::Right : model::Side::Left;
  }
  return sides;
}

void note_issues(const agentlog::IssueList& issues, std::vector<std::string>& problems) {
  if (issues.empty()) return;
  problems.push_back(agentlog::describe(issues.kept().front()) +
                     (issues.total() > 1 ? " (and " + std::to_string(issues.total() - 1) + " more faults)" : ""));
}

}  // namespace

AgentMind::AgentMind(std::vector<AgentPlayer> players, std::shared_ptr<const agentlog::DebugViewSource> views,
                     std::string folder, std::vector<std::string> problems)
    : players_(std::move(players)), views_(std::move(views)), folder_(std::move(folder)),
      problems_(std::move(problems)) {
  std::sort(players_.begin(), players_.end(), [](const AgentPlayer& a, const AgentPlayer& b) {
    const int sa = model::side_index(a.player.side), sb = model::side_index(b.player.side);
    return sa != sb ? sa < sb : a.player.unum < b.player.unum;
  });
}

const AgentPlayer* AgentMind::player(model::PlayerRef ref) const {
  for (const AgentPlayer& p : players_)
    if (p.player == ref) return &p;
  return nullptr;
}

agentlog::CycleData AgentMind::cycle(model::PlayerRef ref, int cycle, agentlog::LevelMask levels) const {
  const AgentPlayer* p = player(ref);
  if (p == nullptr || !p->log) return {};
  agentlog::CycleData data = p->log->decode_cycle(cycle, levels);
  for (agentlog::Shape& s : data.shapes) agentlog::to_server_frame(s, ref.side);
  return data;
}

std::optional<agentlog::DebugView> AgentMind::belief(model::PlayerRef ref, int cycle) const {
  if (!views_) return std::nullopt;
  return views_->view(ref.side, ref.unum, cycle);
}

std::shared_ptr<const AgentMind> load_agent_mind(const std::string& folder, const std::array<std::string, 2>& teams,
                                                 std::string& error, AgentLoadProgress* progress, unsigned threads) {
  std::vector<std::string> ignored;
  const std::vector<AgentFiles> files = agentlog::find_agent_files({folder}, ignored);
  if (files.empty()) {
    error = folder + ": no agent files (TEAM-UNUM.log / .dcl, plain or .gz)";
    return nullptr;
  }
  if (progress) progress->total = files.size();
  std::vector<Opened> opened = open_all(files, progress, threads);
  const auto sides = team_sides(files, opened, teams);
  std::vector<AgentPlayer> players;
  std::vector<std::string> problems;
  auto views = std::make_shared<agentlog::DclViewSource>();
  std::map<std::string, bool> unplaced;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto side = sides.find(files[i].team);
    if (side == sides.end()) {
      unplaced[files[i].team] = true;
      continue;
    }
    const model::PlayerRef ref{side->second, files[i].unum};
    if (opened[i].log) note_issues(opened[i].log->issues(), problems);
    if (opened[i].dcl) {
      note_issues(opened[i].dcl->issues(), problems);
      views->add(ref.side, ref.unum, opened[i].dcl);
    }
    players.push_back({ref, files[i].team, std::move(opened[i].log), opened[i].dcl != nullptr});
  }
  for (const auto& [team, _] : unplaced)
    problems.push_back("team " + team + ": its side is unknown (not in the game log, no .dcl self token): not opened");
  if (players.empty()) {
    error = folder + ": no team's side is known";
    return nullptr;
  }
  std::shared_ptr<const agentlog::DebugViewSource> view_source;
  if (!views->empty()) view_source = std::move(views);
  return std::make_shared<const AgentMind>(std::move(players), std::move(view_source), folder, std::move(problems));
}

std::optional<std::string> agent_folder_beside(const std::string& log_path) {
  const std::filesystem::path dir = std::filesystem::path(log_path).parent_path();
  const std::string folder = dir.empty() ? "." : dir.string();
  std::vector<std::string> ignored;
  if (agentlog::find_agent_files({folder}, ignored).empty()) return std::nullopt;
  return folder;
}

}  // namespace fieldlens::view
