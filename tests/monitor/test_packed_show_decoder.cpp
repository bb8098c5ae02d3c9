// The packed show decoder (fixed-point digits straight into the compact record) gives, for
// every line it takes, the record that fast_decode_show + ShowStore::pack give, byte for byte,
// and takes nearly every show line of the fixture logs.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "monitor/fast_show.h"
#include "monitor/packed_show_decoder.h"
#include "monitor/show_store.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

using test::fixture_path;

// Both paths over the same lines, each into its own store; the records must agree.
struct TwoPaths {
  detail::ShowStore direct_store, general_store;
  model::WorldState world;
  int taken = 0, declined = 0;

  // False on a mismatch (reported); a line neither path takes is skipped.
  void check(std::string_view line) {
    detail::PackedShow direct{}, general{};
    const bool took = decode_log_show_packed(line, direct_store, direct);
    bool had_pm = false, had_tm = false;
    const std::array<model::Team, 2> teams{};
    const bool general_ok = fast_decode_show(line, world, model::PlayMode::Null, teams, had_pm, had_tm) &&
                            general_store.pack(world, general);
    if (!took) {
      ++declined;
      return;
    }
    ++taken;
    ASSERT_TRUE(general_ok) << "the packed decoder took a line the general path refuses: " << line.substr(0, 80);
    general.cycle = world.cycle;
    // Teams and play mode are the timeline's to set; the rest must be the same bytes.
    direct.teams = general.teams;
    direct.play_mode = general.play_mode;
    ASSERT_EQ(std::memcmp(&direct, &general, sizeof(direct)), 0) << line.substr(0, 80);
    for (int s = 0; s < detail::kSlots; ++s) {
      const std::uint16_t a = direct.players[s].attrs[0] | (direct.players[s].attrs[1] << 8);
      ASSERT_EQ(direct_store.attrs[a], general_store.attrs[a]) << "slot " << s;
    }
    ASSERT_EQ(direct_store.counter_bases[direct.counter_base], general_store.counter_bases[general.counter_base]);
  }
};

std::vector<std::string_view> show_lines(const std::string& text) {
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view line(text.data() + at, nl - at);
    if (line.starts_with("(show ")) lines.push_back(line);
    at = nl + 1;
  }
  return lines;
}

TEST(PackedShowDecoder, EveryFixtureShowPacksAsTheGeneralPathPacksIt) {
  int logs = 0;
  for (const char* name : {"game4_short_v6.rcg.gz", "game1_v6.rcg.gz"}) {
    if (!test::have_fixture(name)) continue;
    ++logs;
    const std::string text = test::gunzip_file(fixture_path(name));
    TwoPaths paths;
    for (std::string_view line : show_lines(text)) {
      paths.check(line);
      if (::testing::Test::HasFatalFailure()) return;
    }
    // The fast path is the load's: it must take the real logs' shows, not fall back.
    EXPECT_GE(paths.taken, 0.99 * (paths.taken + paths.declined)) << name;
  }
  if (logs == 0) GTEST_SKIP() << "no fixture logs in " << FIELDLENS_FIXTURES_DIR;
}

// Number forms the server does not write but a log may hold: each either declined (the
// general path decodes it) or packed exactly as the general path packs it.
TEST(PackedShowDecoder, UnusualNumberFormsAreDeclinedOrPackedTheSame) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string text = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::string line(show_lines(text).at(120));
  const std::string player = "((l 2) ";
  const std::size_t at = line.find(player);
  ASSERT_NE(at, std::string::npos);
  // The first number after the state word: player l2's x.
  const std::size_t x = line.find(' ', line.find(' ', at + player.size()) + 1) + 1;
  const std::size_t x_end = line.find(' ', x);
  TwoPaths paths;
  for (const char* form : {"-0", "-0.0000", "0.5000", "12.34567", "1e-3", "-12", "+3", "12.", ".5",
                           "1234567.1", "838.8607", "838.8608", "-838.8608", "00012.5", "1.0E2"}) {
    std::string changed = line;
    changed.replace(x, x_end - x, form);
    SCOPED_TRACE(form);
    paths.check(changed);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // Stamina forms (decimal24) and counters, in player l3.
  const std::size_t s = line.find("(s ", line.find("((l 3) ")) + 3;
  const std::size_t s_end = line.find(' ', s);
  for (const char* form : {"7999.5", "7999.50", "0.0000001", "1048575", "1048576", "-1", "-0", "1.23456789"}) {
    std::string changed = line;
    changed.replace(s, s_end - s, form);
    SCOPED_TRACE(form);
    paths.check(changed);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(paths.taken, 5);
  EXPECT_GT(paths.declined, 5);
}

TEST(PackedShowDecoder, CutLinesAreDeclined) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string text = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::string line(show_lines(text).at(50));
  detail::ShowStore store;
  for (std::size_t cut = 0; cut + 1 < line.size(); cut += 7) {
    // A copy of exactly the cut length, so reading past it would be caught by ASan/valgrind.
    const std::string piece = line.substr(0, cut);
    detail::PackedShow rec{};
    EXPECT_FALSE(decode_log_show_packed(piece, store, rec)) << "cut at " << cut;
  }
  EXPECT_EQ(store.attrs.size(), 0u);  // nothing half-decoded reached the dictionaries
}

}  // namespace
}  // namespace monitor
