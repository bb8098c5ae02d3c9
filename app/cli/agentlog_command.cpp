// `fieldlens agentlog`: what a librcsc agent logged and believed at a cycle, and text search
// over every agent's log.
#include "app/cli/agentlog_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "agentlog/agent_files.h"
#include "agentlog/agent_frame.h"
#include "agentlog/log_search.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "monitor/rcg_reader.h"
#include "monitor/timeline.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

using agentlog::AgentFiles;
using text::terminal_safe;
using Json = nlohmann::json;

constexpr std::size_t kIssuesShown = 5;

std::optional<model::Side> parse_side(const std::string& s) {
  if (s == "l" || s == "left" || s == "L") return model::Side::Left;
  if (s == "r" || s == "right" || s == "R") return model::Side::Right;
  return std::nullopt;
}

std::string side_name(model::Side side) { return std::string(1, model::side_char(side)); }

double rounded(double v) { return std::round(v * 1e4) / 1e4 + 0.0; }  // 4 decimals as the .log; + 0.0: no "-0"

// Faults of one file on `err`: the first few, then how many more. True when there were any.
bool report_issues(const agentlog::IssueList& issues, std::ostream& err) {
  std::size_t shown = 0;
  for (const agentlog::ReadIssue& issue : issues.kept()) {
    if (shown++ == kIssuesShown) break;
    print(err, "fieldlens agentlog: %s\n", terminal_safe(agentlog::describe(issue)).c_str());
  }
  if (issues.total() > shown)
    print(err, "fieldlens agentlog: ... and %llu more faults in %s\n",
          static_cast<unsigned long long>(issues.total() - shown), terminal_safe(issues.kept()[0].file).c_str());
  return !issues.empty();
}

// Which side each team plays: the game log's team names, else the .dcl self tokens.
std::map<std::string, model::Side> team_sides(const std::vector<AgentFiles>& files, const monitor::Timeline* timeline) {
  std::map<std::string, model::Side> sides;
  if (timeline != nullptr && !timeline->empty()) {
    const auto teams = timeline->world(timeline->size() - 1).teams;
    for (const model::Side side : {model::Side::Left, model::Side::Right})
      if (!teams[static_cast<std::size_t>(model::side_index(side))].name.empty())
        sides[teams[static_cast<std::size_t>(model::side_index(side))].name] = side;
  }
  for (const AgentFiles& f : files) {
    if (sides.contains(f.team) || f.dcl_path.empty()) continue;  // the coach's "(s l c)" names a side too
    if (const auto side = agentlog::side_from_dcl(agentlog::DclFile::open(f.dcl_path))) sides[f.team] = *side;
  }
  return sides;
}

Json shape_json(const agentlog::Shape& s) {
  using agentlog::ShapeKind;
  Json j = {{"stopped", s.stopped}, {"level", s.level}, {"type", agentlog::shape_kind_name(s.kind)},
            {"fill", s.fill}, {"color", s.color}, {"x", rounded(s.x)}, {"y", rounded(s.y)}};
  switch (s.kind) {
    case ShapeKind::Point: break;
    case ShapeKind::Line: j["x2"] = rounded(s.x2); j["y2"] = rounded(s.y2); break;
    case ShapeKind::Arc:
      j["r"] = rounded(s.r); j["start"] = rounded(s.start); j["span"] = rounded(s.span);
      break;
    case ShapeKind::Circle: j["r"] = rounded(s.r); break;
    case ShapeKind::Triangle:
      j["x2"] = rounded(s.x2); j["y2"] = rounded(s.y2); j["x3"] = rounded(s.x3); j["y3"] = rounded(s.y3);
      break;
    case ShapeKind::Rect: j["w"] = rounded(s.w); j["h"] = rounded(s.h); break;
    case ShapeKind::Sector:
      j["r_min"] = rounded(s.r_min); j["r_max"] = rounded(s.r_max);
      j["start"] = rounded(s.start); j["span"] = rounded(s.span);
      break;
    case ShapeKind::Text: j["text"] = s.text; break;
  }
  return j;
}

Json xy(const model::Vec2& p) { return {{"x", rounded(p.x())}, {"y", rounded(p.y())}}; }

Json belief_json(const agentlog::DebugView& v) {
  Json j;
  j["self"] = v.self ? Json{{"x", rounded(v.self->pos.x())},
                            {"y", rounded(v.self->pos.y())},
                            {"body", rounded(v.self->body)}}
                     : Json(nullptr);
  j["ball"] = v.ball ? xy(v.ball->pos) : Json(nullptr);
  for (const char* key : {"teammates", "opponents"}) {
    Json list = Json::array();
    for (const agentlog::PlayerBelief& p : key[0] == 't' ? v.teammates : v.opponents)
      list.push_back({{"unum", p.unum}, {"x", rounded(p.pos.x())}, {"y", rounded(p.pos.y())}});
    j[key] = std::move(list);
  }
  Json unknown = Json::array();
  for (const agentlog::PlayerBelief& p : v.unknown) unknown.push_back(xy(p.pos));
  j["unknown"] = std::move(unknown);
  j["target_point"] = v.target_point ? xy(*v.target_point) : Json(nullptr);
  j["target_teammate"] = v.target_teammate ? Json(*v.target_teammate) : Json(nullptr);
  j["message"] = v.message;
  j["say"] = v.say ? Json(*v.say) : Json(nullptr);
  return j;
}

struct Truth {
  Json truth, error;
  std::vector<std::string> lines;  // for the text output
};

Truth truth_and_error(const agentlog::DebugView& belief, const model::WorldState& world, model::Side side, int unum) {
  Truth t;
  auto player_xy = [](const model::Player& p) {
    return Json{{"x", rounded(p.position.x())}, {"y", rounded(p.position.y())}};
  };
  const model::Player& self = world.player(side, unum);
  t.truth["self"] = self.on_pitch() ? Json{{"x", rounded(self.position.x())}, {"y", rounded(self.position.y())},
                                           {"body", rounded(self.body_deg)}}
                                    : Json(nullptr);
  t.truth["ball"] = xy(world.ball.position);
  Json errors;
  errors["self"] =
      belief.self && self.on_pitch() ? Json(rounded((belief.self->pos - self.position).norm())) : Json(nullptr);
  errors["ball"] = belief.ball ? Json(rounded((belief.ball->pos - world.ball.position).norm())) : Json(nullptr);
  for (const bool mates : {true, false}) {
    const model::Side their = mates ? side : model::opponent(side);
    Json truth_list = Json::array(), error_list = Json::array();
    for (int n = 1; n <= model::kMaxPlayersPerSide; ++n) {
      const model::Player& p = world.player(their, n);
      if (!p.on_pitch() || (mates && n == unum)) continue;
      Json one = player_xy(p);
      one["unum"] = n;
      truth_list.push_back(std::move(one));
    }
    for (const agentlog::PlayerBelief& b : mates ? belief.teammates : belief.opponents) {
      if (b.unum < 1 || b.unum > model::kMaxPlayersPerSide) continue;
      const model::Player& p = world.player(their, b.unum);
      if (!p.on_pitch()) continue;
      error_list.push_back({{"unum", b.unum}, {"distance", rounded((b.pos - p.position).norm())}});
    }
    t.truth[mates ? "teammates" : "opponents"] = std::move(truth_list);
    errors[mates ? "teammates" : "opponents"] = std::move(error_list);
  }
  t.error = std::move(errors);
  return t;
}

void print_messages_text(std::ostream& out, int cycle, const agentlog::CycleData& data) {
  print(out, "messages: %zu\n", data.messages.size());
  for (const agentlog::Message& m : data.messages)
    print(out, "  %d,%d %-13s %s\n", cycle, m.stopped, agentlog::level_names(m.level).c_str(),
          terminal_safe(m.text).c_str());
  print(out, "shapes: %zu\n", data.shapes.size());
  for (const agentlog::Shape& s : data.shapes) {
    print(out, "  %d,%d %-13s %s%s (%.4f, %.4f)", cycle, s.stopped, agentlog::level_names(s.level).c_str(),
          s.fill ? "filled " : "", std::string(agentlog::shape_kind_name(s.kind)).c_str(), s.x, s.y);
    using agentlog::ShapeKind;
    if (s.kind == ShapeKind::Line) print(out, " to (%.4f, %.4f)", s.x2, s.y2);
    if (s.kind == ShapeKind::Triangle) print(out, " (%.4f, %.4f) (%.4f, %.4f)", s.x2, s.y2, s.x3, s.y3);
    if (s.kind == ShapeKind::Circle || s.kind == ShapeKind::Arc) print(out, " r %.4f", s.r);
    if (s.kind == ShapeKind::Arc || s.kind == ShapeKind::Sector) print(out, " start %.1f span %.1f", s.start, s.span);
    if (s.kind == ShapeKind::Sector) print(out, " r %.4f..%.4f", s.r_min, s.r_max);
    if (s.kind == ShapeKind::Rect) print(out, " w %.4f h %.4f", s.w, s.h);
    if (s.kind == ShapeKind::Text) print(out, " \"%s\"", terminal_safe(s.text).c_str());
    if (!s.color.empty()) print(out, " %s", terminal_safe(s.color).c_str());
    print(out, "\n");
  }
}

void print_belief_text(std::ostream& out, const agentlog::DebugView& v) {
  print(out, "belief (stopped %d, server frame):\n", v.time.stopped);
  if (v.self)
    print(out, "  self      (%.2f, %.2f) body %.1f  counts p%d v%d f%d\n", v.self->pos.x(), v.self->pos.y(),
          v.self->body, v.self->counts.pos, v.self->counts.vel, v.self->counts.face);
  if (v.ball)
    print(out, "  ball      (%.2f, %.2f)  counts g%d r%d v%d\n", v.ball->pos.x(), v.ball->pos.y(), v.ball->counts.pos,
          v.ball->counts.rpos, v.ball->counts.vel);
  for (const agentlog::PlayerBelief& p : v.teammates)
    print(out, "  teammate  %2d (%.2f, %.2f)  counts p%d\n", p.unum, p.pos.x(), p.pos.y(), p.counts.pos);
  for (const agentlog::PlayerBelief& p : v.opponents)
    print(out, "  opponent  %2d (%.2f, %.2f)  counts p%d\n", p.unum, p.pos.x(), p.pos.y(), p.counts.pos);
  for (const agentlog::PlayerBelief& p : v.unknown)
    print(out, "  unknown      (%.2f, %.2f)  counts p%d\n", p.pos.x(), p.pos.y(), p.counts.pos);
  if (v.target_point) print(out, "  target point (%.2f, %.2f)\n", v.target_point->x(), v.target_point->y());
  if (v.target_teammate) print(out, "  target teammate %d\n", *v.target_teammate);
  if (v.say) print(out, "  say       %s\n", terminal_safe(*v.say).c_str());
  if (!v.message.empty()) print(out, "  message   %s\n", terminal_safe(v.message).c_str());
}

void print_error_text(std::ostream& out, const Json& error) {
  print(out, "error (m):");
  if (error["self"].is_number()) print(out, " self %.3f", error["self"].get<double>());
  if (error["ball"].is_number()) print(out, " ball %.3f", error["ball"].get<double>());
  for (const char* key : {"teammates", "opponents"})
    for (const Json& e : error[key])
      print(out, " %c%d %.3f", key[0] == 't' ? 't' : 'o', e["unum"].get<int>(), e["distance"].get<double>());
  print(out, "\n");
}

int run_grep(const AgentlogOptions& o, const std::vector<AgentFiles>& files,
             const std::map<std::string, model::Side>& sides, agentlog::LevelMask levels,
             std::optional<model::Side> side, std::ostream& out, std::ostream& err) {
  std::vector<const AgentFiles*> chosen;
  std::vector<std::string> paths;
  for (const AgentFiles& f : files) {
    if (f.log_path.empty()) continue;
    if (side) {
      const auto it = sides.find(f.team);
      if (it == sides.end() || it->second != *side || f.unum != o.unum) continue;
    }
    chosen.push_back(&f);
    paths.push_back(f.log_path);
  }
  if (paths.empty()) {
    print(err, "fieldlens agentlog: no debug log (TEAM-UNUM.log) to search%s\n", side ? " for that player" : "");
    return kExitFailure;
  }
  const auto logs = agentlog::open_logs(paths, o.threads);
  std::vector<const agentlog::DebugLog*> view;
  bool faults = false;
  for (const auto& log : logs) {
    view.push_back(log.get());
    faults |= report_issues(log->issues(), err);
  }
  const auto hits = agentlog::search_logs(view, o.grep, levels, o.threads);
  Json matches = Json::array();
  for (const agentlog::SearchHit& hit : hits) {
    const AgentFiles& f = *chosen[hit.log];
    const auto it = sides.find(f.team);
    const Json side_json = it != sides.end() ? Json(side_name(it->second)) : Json(nullptr);
    if (o.json) {
      matches.push_back({{"player", {{"side", side_json}, {"unum", f.unum}}}, {"team", f.team}, {"cycle", hit.cycle}});
    } else {
      print(out, "%s %d (%s) cycle %d\n", it != sides.end() ? side_name(it->second).c_str() : "?", f.unum,
            terminal_safe(f.team).c_str(), hit.cycle);
    }
  }
  if (o.json) out << text::json_dump(Json{{"grep", o.grep}, {"matches", std::move(matches)}}, 2) << "\n";
  else print(out, "%zu matches in %zu logs\n", hits.size(), logs.size());
  return faults ? kExitFailure : kExitOk;
}

// The options checked: the level mask and the player, or a usage error's exit code.
struct Request {
  agentlog::LevelMask levels = 0;
  std::optional<model::Side> side;
};
std::optional<int> check_request(const AgentlogOptions& o, Request& request, std::ostream& err) {
  const auto levels = agentlog::parse_levels(o.levels);
  if (!levels) {
    print(err, "fieldlens agentlog: --levels %s: not a level list (SYSTEM,PASS,... all, none) or mask\n",
          terminal_safe(o.levels).c_str());
    return kExitBadUsage;
  }
  request.levels = *levels;
  if (!o.side.empty()) {
    request.side = parse_side(o.side);
    if (!request.side || o.unum < 1 || o.unum > agentlog::kCoachNumber) {
      print(err, "fieldlens agentlog: --player wants SIDE (l or r) and UNUM (1..11, 12 the coach)\n");
      return kExitBadUsage;
    }
  }
  if (o.grep.empty() && (!request.side || o.cycle < 0)) {
    print(err, "fieldlens agentlog: give --player SIDE UNUM and --cycle C, or --grep TEXT\n");
    return kExitBadUsage;
  }
  return std::nullopt;
}

const AgentFiles* find_player(const std::vector<AgentFiles>& files, const std::map<std::string, model::Side>& sides,
                              model::Side side, int unum, std::ostream& err) {
  const AgentFiles* player = nullptr;
  for (const AgentFiles& f : files) {
    const auto it = sides.find(f.team);
    if (it != sides.end() && it->second == side && f.unum == unum) player = &f;
  }
  if (player == nullptr) {
    print(err, "fieldlens agentlog: no files of player %s %d (teams by side:", side_name(side).c_str(), unum);
    for (const auto& [team, s] : sides) print(err, " %s=%s", terminal_safe(team).c_str(), side_name(s).c_str());
    print(err, "%s)\n", sides.empty() ? " unknown: give --log GAME.rcg or the .dcl files" : "");
  }
  return player;
}

// One player's cycle: the log's messages and shapes, the .dcl belief, the truth beside it.
struct CycleReport {
  agentlog::CycleData data;
  std::optional<agentlog::DebugView> belief;
  std::optional<Truth> truth;
  bool faults = false;
};
CycleReport read_cycle(const AgentlogOptions& o, const AgentFiles& player, model::Side side, agentlog::LevelMask levels,
                       const std::optional<monitor::LoadResult>& game, std::ostream& err) {
  CycleReport r;
  if (!player.log_path.empty()) {
    const agentlog::DebugLog log = agentlog::DebugLog::open(player.log_path);
    r.faults |= report_issues(log.issues(), err);
    r.data = log.decode_cycle(o.cycle, levels);
    r.faults |= report_issues(r.data.issues, err);
    for (agentlog::Shape& s : r.data.shapes) agentlog::to_server_frame(s, side);
  }
  if (!player.dcl_path.empty()) {
    const agentlog::DclFile dcl = agentlog::DclFile::open(player.dcl_path);
    r.faults |= report_issues(dcl.issues(), err);
    const auto records = dcl.cycle_records(o.cycle);
    if (!records.empty()) {
      r.belief = dcl.decode(records.front());
      if (r.belief->skipped_tokens != 0)
        print(err, "fieldlens agentlog: %s:%llu: %u tokens skipped (first: %s)\n",
              terminal_safe(player.dcl_path).c_str(), static_cast<unsigned long long>(records.front().line),
              r.belief->skipped_tokens, terminal_safe(r.belief->first_problem).c_str());
      agentlog::to_server_frame(*r.belief, agentlog::side_of(*r.belief).value_or(side));
    }
  }
  if (game && r.belief && !game->timeline->empty()) {
    const monitor::Timeline& timeline = *game->timeline;
    auto index = timeline.index_of(o.cycle, r.belief->time.stopped);
    if (!index) index = timeline.index_of(o.cycle, 0);
    if (index) r.truth = truth_and_error(*r.belief, timeline.world(*index), side, o.unum);
  }
  return r;
}

void print_cycle(const AgentlogOptions& o, const AgentFiles& player, model::Side side, const CycleReport& r,
                 bool with_game, std::ostream& out) {
  if (o.json) {
    Json j;
    j["player"] = {{"side", side_name(side)}, {"unum", o.unum}};
    j["cycle"] = o.cycle;
    Json messages = Json::array(), shapes = Json::array();
    for (const agentlog::Message& m : r.data.messages)
      messages.push_back({{"stopped", m.stopped}, {"level", m.level}, {"text", m.text}});
    for (const agentlog::Shape& s : r.data.shapes) shapes.push_back(shape_json(s));
    j["messages"] = std::move(messages);
    j["shapes"] = std::move(shapes);
    j["belief"] = r.belief ? belief_json(*r.belief) : Json(nullptr);
    if (with_game) {
      j["truth"] = r.truth ? r.truth->truth : Json(nullptr);
      j["error"] = r.truth ? r.truth->error : Json(nullptr);
    }
    out << text::json_dump(j, 2) << "\n";
  } else {
    print(out, "player %s %d (%s), cycle %d\n", side_name(side).c_str(), o.unum, terminal_safe(player.team).c_str(),
          o.cycle);
    print_messages_text(out, o.cycle, r.data);
    if (r.belief) print_belief_text(out, *r.belief);
    else print(out, "belief: none (no .dcl record of this cycle)\n");
    if (r.truth) print_error_text(out, r.truth->error);
  }
  out.flush();
}

}  // namespace

int run_agentlog(const AgentlogOptions& o, std::ostream& out, std::ostream& err) {
  Request request;
  if (const auto usage = check_request(o, request, err)) return *usage;
  std::vector<std::string> ignored;
  const std::vector<AgentFiles> files = agentlog::find_agent_files(o.paths, ignored);
  if (files.empty()) {
    print(err, "fieldlens agentlog: no agent files (TEAM-UNUM.log / .dcl, plain or .gz) in the paths given\n");
    return kExitFailure;
  }
  std::optional<monitor::LoadResult> game;
  if (!o.log_path.empty()) {
    game = monitor::load_rcg_file(o.log_path);
    if (game->error) {
      print(err, "fieldlens agentlog: %s: %s\n", terminal_safe(o.log_path).c_str(),
            terminal_safe(game->error->message).c_str());
      if (game->timeline->empty()) return kExitFailure;
    }
  }
  const auto sides = team_sides(files, game ? game->timeline.get() : nullptr);
  if (!o.grep.empty()) return run_grep(o, files, sides, request.levels, request.side, out, err);
  const AgentFiles* player = find_player(files, sides, *request.side, o.unum, err);
  if (player == nullptr) return kExitFailure;
  const CycleReport report = read_cycle(o, *player, *request.side, request.levels, game, err);
  print_cycle(o, *player, *request.side, report, game.has_value(), out);
  return report.faults ? kExitFailure : kExitOk;
}

void add_agentlog_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<AgentlogOptions>();
  auto player = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = root.add_subcommand(
      "agentlog", "An agent's librcsc debug log and debug-server (.dcl) data at a cycle, or a search over all agents");
  cmd->add_option("paths", options->paths, "Directory of TEAM-UNUM.log / .dcl files, or the files (plain or .gz)")
      ->required();
  cmd->add_option("--log", options->log_path, "The game log: which team plays which side, and the truth");
  cmd->add_option("--player", *player, "SIDE UNUM (l or r, 1..11; 12 the coach)")->expected(2);
  cmd->add_option("--cycle", options->cycle, "The cycle (every stopped step of it)");
  cmd->add_option("--levels", options->levels, "Levels: names (SYSTEM,PASS,TEAM...; all; none) or a mask");
  cmd->add_option("--grep", options->grep, "List the (player, cycle) pairs whose messages contain TEXT");
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->callback([&run, options, player] {
    if (player->size() == 2) {
      options->side = (*player)[0];
      try {
        options->unum = std::stoi((*player)[1]);
      } catch (const std::exception&) {
        options->unum = -1;
      }
    }
    run = [options] { return run_agentlog(*options, std::cout, std::cerr); };
  });
}

}  // namespace fieldlens::cli
