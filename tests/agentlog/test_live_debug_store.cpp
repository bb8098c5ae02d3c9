// The live debug store fed with every datagram the fixture game's 22 players sent to a debug
// server: what it holds agrees with each player's own .dcl file, within its memory bound.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "agentlog/live_debug_store.h"
#include "tests/agentlog/agent_fixture.h"
#include "tests/agentlog/dcl_compare.h"

using namespace agentlog;
using namespace agentlog_test;

namespace {

// Read once for the whole executable (~0.1 s).
const std::vector<std::string>& capture() {
  static const std::vector<std::string> datagrams = debug_server_datagrams();
  return datagrams;
}

// Four of the 22 (a goalie and a forward a side): the tests of the bound, a second game and
// threads need not pay for all.
const std::vector<std::string> kFour{"HeliosL-1", "HeliosL-10", "HeliosR-1", "HeliosR-10"};
const std::vector<std::string>& four_players_datagrams() {
  static const std::vector<std::string> datagrams = [] {
    std::vector<std::string> out;
    for (const std::string& d : capture())
      for (const char* self : {"(s l 1 ", "(s l 10 ", "(s r 1 ", "(s r 10 "})
        if (d.find(self) != std::string::npos) out.push_back(d);
    return out;
  }();
  return datagrams;
}

#define REQUIRE_CAPTURE(datagrams)                                                          \
  if ((datagrams).empty()) GTEST_SKIP() << "game5_debug debug-server capture absent (" \
                                        << fixture_dir() << "/game5_debugserver.bin.gz)"

// Every `step`-th cycle of [first, last], and the foul's 31 stopped steps (68,0 ... 68,30).
std::vector<int> cycles(int first, int last, int step = 5) {
  std::vector<int> out;
  for (int c = first; c <= last; c += step) out.push_back(c);
  if (first <= 68 && 68 <= last && (68 - first) % step != 0) out.push_back(68);
  return out;
}

TEST(LiveDebugStore, HoldsWhatEachPlayersDclFileHolds) {
  const auto& datagrams = capture();
  REQUIRE_CAPTURE(datagrams);
  LiveDebugStore store;
  for (const std::string& d : datagrams) store.add(d);
  const LiveDebugCounts c = store.counts();
  EXPECT_EQ(c.accepted, 9913u - 22u);
  EXPECT_EQ(c.unattributed, 22u);  // agent-debug.md 4: 22 datagrams with no self token
  EXPECT_EQ(c.rejected, 0u) << c.first_rejection;
  EXPECT_EQ(c.restarts, 0u);
  EXPECT_EQ(store.agents(), 22u);
  // Cycle 300 is time_over: the .dcl skips its decisions, the UDP stream does not.
  const DclComparison cmp = compare_with_dcl(store, cycles(0, 299));
  EXPECT_GE(cmp.compared, 22u * 60u);
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
  EXPECT_EQ(store.newest_cycle(model::Side::Right, 10), 300);
  EXPECT_FALSE(store.view(model::Side::Right, 10, 301));
  EXPECT_FALSE(store.view(model::Side::Left, 12, 50));
}

TEST(LiveDebugStore, KeepsTheNewestCyclesCompressed) {
  const auto& datagrams = four_players_datagrams();
  REQUIRE_CAPTURE(datagrams);
  LiveDebugStore store(LiveDebugBound{100, 16});
  for (const std::string& d : datagrams) store.add(d);
  ASSERT_EQ(store.agents(), 4u);
  // At least the newest 100 cycles an agent, and less than a chunk (16) more.
  EXPECT_LT(store.cycles_kept(), 4u * (100u + 16u));
  EXPECT_GE(store.cycles_kept(), 4u * 100u);
  EXPECT_GT(store.counts().cycles_dropped, 4u * 150u);
  EXPECT_FALSE(store.text(model::Side::Left, 10, 150));
  const DclComparison cmp = compare_with_dcl(store, cycles(200, 299), kFour);
  EXPECT_EQ(cmp.compared, 4u * 20u);
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
  // All but the newest 16..31 cycles of each agent are compressed: the store takes well under
  // two thirds of the text it holds (the inflated chunks the reads above keep included).
  std::size_t kept_text = 0;
  for (const model::Side side : {model::Side::Left, model::Side::Right})
    for (int unum = 1; unum <= 11; ++unum)
      for (int cycle = 0; cycle <= 300; ++cycle)
        if (const auto t = store.text(side, unum, cycle)) kept_text += t->size();
  EXPECT_LT(store.memory_bytes(), kept_text * 2 / 3);
}

TEST(LiveDebugStore, ASecondGameStartsEachAgentAgain) {
  const auto& datagrams = four_players_datagrams();
  REQUIRE_CAPTURE(datagrams);
  LiveDebugStore store;
  // The end of a game (its last ~60 cycles), then a whole one from cycle 0.
  for (std::size_t i = datagrams.size() * 4 / 5; i < datagrams.size(); ++i) store.add(datagrams[i]);
  for (const std::string& d : datagrams) store.add(d);
  EXPECT_EQ(store.counts().restarts, 4u);  // each agent's cycle went from 300 back to 0 once
  const DclComparison cmp = compare_with_dcl(store, cycles(0, 299), kFour);
  EXPECT_GE(cmp.compared, 4u * 60u);
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
}

TEST(LiveDebugStore, ReadsWhileTheNetworkThreadAdds) {
  const auto& datagrams = four_players_datagrams();
  REQUIRE_CAPTURE(datagrams);
  LiveDebugStore store(LiveDebugBound{120, 16});
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (const std::string& d : datagrams) store.add(d);
    done = true;
  });
  // Whatever the reads meet (depends on timing), each view found is a whole message of its agent.
  std::size_t wrong = 0;
  while (!done) {
    for (int cycle = 0; cycle <= 300; cycle += 7)
      if (const auto v = store.view(model::Side::Right, 10, cycle))
        wrong += !v->self || v->self->unum != 10 || v->time.cycle != cycle;
  }
  writer.join();
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(store.counts().accepted, datagrams.size());
  const DclComparison cmp = compare_with_dcl(store, cycles(200, 299), kFour);
  EXPECT_EQ(cmp.compared, 4u * 20u);
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
}

}  // namespace

namespace {

TEST(LiveDebugStore, ALateDatagramForACompressedCycleIsDropped) {
  const auto& datagrams = capture();
  REQUIRE_CAPTURE(datagrams);
  // HeliosL-10's messages only; then its first message of cycle 50 again, long after cycle 50
  // was compressed.
  LiveDebugStore store;
  const std::string* early = nullptr;
  for (const std::string& d : datagrams) {
    if (d.find("(s l 10 ") == std::string::npos) continue;
    store.add(d);
    if (!early && d.find("(time 50,0)") != std::string::npos) early = &d;
  }
  ASSERT_NE(early, nullptr);
  const auto before = store.text(model::Side::Left, 10, 50);
  ASSERT_TRUE(before);
  EXPECT_TRUE(store.add(*early));  // the reason it was not stored
  EXPECT_EQ(store.counts().late, 1u);
  EXPECT_EQ(store.text(model::Side::Left, 10, 50), before);
}

}  // namespace
