#include "tests/agentlog/dcl_compare.h"

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "tests/agentlog/agent_fixture.h"

namespace agentlog_test {
namespace {

// The fields the Agent panel and the belief layer read, equal in both views.
std::string view_difference(const agentlog::DebugView& a, const agentlog::DebugView& b) {
  if (a.time != b.time) return "time";
  if (!a.self || !b.self || a.self->pos != b.self->pos || a.self->body != b.self->body) return "self";
  if (a.ball.has_value() != b.ball.has_value() || (a.ball && a.ball->pos != b.ball->pos)) return "ball";
  if (a.teammates.size() != b.teammates.size() || a.opponents.size() != b.opponents.size() ||
      a.unknown.size() != b.unknown.size())
    return "players";
  for (std::size_t i = 0; i < a.opponents.size(); ++i)
    if (a.opponents[i].pos != b.opponents[i].pos) return "opponent " + std::to_string(i);
  if (a.shapes.size() != b.shapes.size()) return "shapes";
  for (std::size_t i = 0; i < a.shapes.size(); ++i)
    if (a.shapes[i].x != b.shapes[i].x || a.shapes[i].y != b.shapes[i].y) return "shape " + std::to_string(i);
  if (a.message != b.message || a.say != b.say || a.target_point != b.target_point) return "message / say / target";
  return {};
}

}  // namespace

DclComparison compare_with_dcl(const agentlog::LiveDebugStore& store, const std::vector<int>& cycles,
                               const std::vector<std::string>& only) {
  DclComparison out;
  auto miss = [&out](const std::string& what) {
    if (out.mismatches++ == 0) out.first = what;
  };
  for (const std::string& player : only.empty() ? players() : only) {
    const model::Side side = player.rfind("HeliosL", 0) == 0 ? model::Side::Left : model::Side::Right;
    const int unum = std::stoi(player.substr(player.find('-') + 1));
    const auto dcl = agentlog::DclFile::open(fixture_dir() + "/" + player + ".dcl.gz");
    for (const int cycle : cycles) {
      const auto records = dcl.cycle_records(cycle);
      if (records.empty()) continue;
      ++out.compared;
      const std::string where = player + " cycle " + std::to_string(cycle) + ": ";
      const std::optional<std::string> text = store.text(side, unum, cycle);
      if (!text) {
        miss(where + "not in the store");
        continue;
      }
      if (*text != dcl.text(records.back())) {
        miss(where + "text differs from the .dcl's last record");
        continue;
      }
      agentlog::DebugView expected = dcl.decode(records.back());
      agentlog::to_server_frame(expected, side);
      const std::optional<agentlog::DebugView> got = store.view(side, unum, cycle);
      if (const std::string d = got ? view_difference(*got, expected) : "no view"; !d.empty()) miss(where + d);
    }
  }
  return out;
}

}  // namespace agentlog_test
