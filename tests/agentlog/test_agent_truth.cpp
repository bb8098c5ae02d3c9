// What the agents believe, turned to the server's frame, against the game log at the same
// (cycle, stopped): both sides' believed self positions agree with the server's within the
// agents' localisation error; as written (without the turn) the right side's are far off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "monitor/rcg_reader.h"
#include "monitor/timeline.h"
#include "tests/agentlog/agent_fixture.h"

using namespace agentlog;
using namespace agentlog_test;

namespace {

struct Errors {
  std::vector<double> turned, as_written;
  std::vector<double> settled;  // turned, away from play-mode changes
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

Errors self_errors(const monitor::Timeline& timeline, const std::string& team, model::Side side) {
  Errors out;
  for (int unum = 1; unum <= 11; ++unum) {
    const DclFile dcl = DclFile::open(fixture_dir() + "/" + team + "-" + std::to_string(unum) + ".dcl.gz");
    for (const DclRecord& record : dcl.records()) {
      // Before cycle 5 players are still moving into place; the doc's comparison starts there.
      if (record.time.cycle < 5) continue;
      const auto index = timeline.index_of(record.time.cycle, record.time.stopped);
      if (!index) continue;
      DebugView view = dcl.decode(record);
      if (!view.self) continue;
      const model::Vec2 written = view.self->pos;
      to_server_frame(view, side);
      const model::Vec2 truth = timeline.world(*index).player(side, unum).position;
      out.turned.push_back((view.self->pos - truth).norm());
      out.as_written.push_back((written - truth).norm());
      bool near_change = false;
      for (const monitor::PlayModeChange& change : timeline.play_mode_changes())
        near_change |= record.time.cycle >= change.cycle && record.time.cycle <= change.cycle + 2;
      if (!near_change) out.settled.push_back(out.turned.back());
    }
  }
  return out;
}

}  // namespace

TEST(AgentBeliefVsTruth, SelfPositionAgreesWithTheGameLogOnBothSides) {
  if (!fixture_present()) GTEST_SKIP() << "game5_debug fixture absent (" << fixture_dir() << ")";
  const monitor::LoadResult loaded = monitor::load_rcg_file(fixture_dir() + "/game5_v6.rcg.gz");
  ASSERT_FALSE(loaded.error.has_value());
  const monitor::Timeline& timeline = *loaded.timeline;
  for (const auto& [team, side] : {std::pair{std::string("HeliosR"), model::Side::Right},
                                   std::pair{std::string("HeliosL"), model::Side::Left}}) {
    SCOPED_TRACE(team);
    const Errors e = self_errors(timeline, team, side);
    ASSERT_GT(e.turned.size(), 11u * 250u);
    const double median = percentile(e.turned, 0.5), p99 = percentile(e.turned, 0.99);
    const double worst = *std::max_element(e.turned.begin(), e.turned.end());
    const double settled_worst = *std::max_element(e.settled.begin(), e.settled.end());
    std::printf("%s: %zu records, self error median %.3f m, p99 %.3f m, max %.3f m (%.3f m away from "
                "play-mode changes)\n", team.c_str(), e.turned.size(), median, p99, worst, settled_worst);
    // The bound is the agents' localisation error: librcsc localises from flags whose
    // distances the server quantises (quantize_step_l 0.01 in log space, ~1% of the distance:
    // 0.3-0.6 m for flags 30-60 m away), averaged over several flags. Measured: median
    // ~0.035 m, p99 ~0.2 m, no record beyond 0.3 m, except in the 2 cycles after a play-mode
    // change, when the server moves players (kick_in_l at 99 pushes HeliosR-4 1.9 m away from
    // the ball) and the agent sees it a cycle later. A wrong frame is metres off everywhere.
    EXPECT_LT(median, 0.1);
    EXPECT_LT(p99, 0.5);
    EXPECT_LT(settled_worst, 1.0);
    EXPECT_LT(worst, 2.5);
    if (side == model::Side::Right) {
      EXPECT_GT(percentile(e.as_written, 0.5), 5.0);
    }
  }
}
