// Loading on several threads gives exactly what loading on one gives: the same timeline
// (every show, side table and parameter), the same fault at the same byte and line, on
// every fixture log and on cut and corrupted copies of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "monitor/piece_crew.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

using test::fixture_path;

void expect_same_load(const LoadResult& serial, const LoadResult& parallel, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(serial.error.has_value(), parallel.error.has_value())
      << (serial.error ? serial.error->message : parallel.error->message);
  if (serial.error) {
    EXPECT_EQ(serial.error->byte_offset, parallel.error->byte_offset);
    EXPECT_EQ(serial.error->line, parallel.error->line);
    EXPECT_EQ(serial.error->message, parallel.error->message);
  }
  EXPECT_EQ(serial.log_version, parallel.log_version);
  EXPECT_EQ(serial.text_bytes, parallel.text_bytes);
  EXPECT_EQ(serial.gzip, parallel.gzip);
  const Timeline& a = *serial.timeline;
  const Timeline& b = *parallel.timeline;
  test::expect_equal_timelines(a, b);
  EXPECT_EQ(a.player_type_changes(), b.player_type_changes());
  EXPECT_EQ(a.current_play_mode(), b.current_play_mode());
  EXPECT_EQ(a.uncompact_show_count(), b.uncompact_show_count());
  for (int cycle : {1, 2, 3000, 8000, 99999})
    EXPECT_EQ(a.index_of(cycle), b.index_of(cycle)) << "cycle " << cycle;
}

TEST(RcgParallel, EveryFixtureLogLoadsTheSameOnOneAndOnSeveralThreads) {
  int logs = 0;
  for (const char* name : {"game1_v6.rcg.gz", "game4_short_v6.rcg.gz"}) {
    if (!test::have_fixture(name)) continue;
    ++logs;
    const std::string plain = test::gunzip_file(fixture_path(name));
    const LoadResult serial = load_rcg_bytes(plain, {}, 1);
    ASSERT_FALSE(serial.error) << serial.error->message;
    const bool big = std::string(name) == "game1_v6.rcg.gz";  // one extra count only: keep it quick
    for (unsigned threads : big ? std::vector<unsigned>{2} : std::vector<unsigned>{2, 5})
      expect_same_load(serial, load_rcg_bytes(plain, {}, threads),
                       std::string(name) + " on " + std::to_string(threads) + " threads");
  }
  // Through gzip: the text comes in inflated pieces, each parsed on the threads.
  if (test::have_fixture("game4_short_v6.rcg.gz")) {
    const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
    expect_same_load(load_rcg_bytes(packed, {}, 1), load_rcg_bytes(packed, {}, 3), "game4 gzip");
  }
  if (logs == 0) GTEST_SKIP() << "no fixture logs in " << FIELDLENS_FIXTURES_DIR;
}

TEST(RcgParallel, CutLogsFaultAtTheSameByteAndLine) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  std::mt19937 rng(2024);
  std::uniform_int_distribution<std::size_t> pick(1, plain.size() - 1);
  for (int k = 0; k < 40; ++k) {
    const std::string_view cut = std::string_view(plain).substr(0, pick(rng));
    expect_same_load(load_rcg_bytes(cut, {}, 1), load_rcg_bytes(cut, {}, 4),
                     "cut at " + std::to_string(cut.size()));
  }
}

TEST(RcgParallel, CorruptedLogsFaultAtTheSameByteAndLine) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  std::mt19937 rng(99);
  int faults = 0;
  for (int k = 0; k < 60; ++k) {
    std::string bytes = plain;
    std::uniform_int_distribution<std::size_t> pos(0, bytes.size() - 1);
    for (int f = 0; f < 1 + k % 4; ++f) {
      const std::size_t at = pos(rng);
      bytes[at] = static_cast<char>(bytes[at] ^ (1 << (rng() % 8)));
    }
    const LoadResult serial = load_rcg_bytes(bytes, {}, 1);
    faults += serial.error.has_value();
    expect_same_load(serial, load_rcg_bytes(bytes, {}, 3), "flips #" + std::to_string(k));
  }
  EXPECT_GT(faults, 10);  // the flips did hit the parser, not only numbers' digits
}

// Inflating on a second thread (overlapped with parsing) faults where inflating in turn does.
TEST(RcgParallel, CutAndCorruptedGzipFaultTheSameWithTheInflaterOnItsOwnThread) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(1, packed.size() - 1);
  for (int k = 0; k < 30; ++k) {
    std::string bytes = packed;
    if (k % 2 == 0) bytes.resize(pick(rng));
    else bytes[pick(rng)] ^= static_cast<char>(1 << (rng() % 8));
    expect_same_load(load_rcg_bytes(bytes, {}, 1), load_rcg_bytes(bytes, {}, 2),
                     (k % 2 == 0 ? "gzip cut at " : "gzip flip #") + std::to_string(k));
  }
}

// A show broken in the second half (a helper thread's part) keeps everything before it.
TEST(RcgParallel, AFaultInAHelpersPartKeepsEveryShowBeforeIt) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::size_t line = plain.find("\n(show 150 ") + 1;
  ASSERT_GT(line, plain.size() / 2);
  plain[line + 12] = 'x';  // "((x) ...": no such object
  const LoadResult serial = load_rcg_bytes(plain, {}, 1);
  const LoadResult parallel = load_rcg_bytes(plain, {}, 2);
  ASSERT_TRUE(parallel.error);
  EXPECT_EQ(parallel.error->byte_offset, line);
  EXPECT_EQ(parallel.timeline->key(parallel.timeline->size() - 1).cycle, 149);
  expect_same_load(serial, parallel, "show 150 broken");
}

// The text in memory is cut once into pieces shared between the threads: a show broken on
// the first show line of a piece (mostly the piece's first line), or on the last one before
// it, faults where the serial load does, whichever thread (front or back) took that piece.
TEST(RcgParallel, AFaultRightAtOrBeforeACutBetweenPiecesIsFoundTheSame) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  int exactly_at_a_cut = 0;
  for (unsigned threads : {2u, 3u}) {
    // The cut the loader makes: the whole text up to its last newline.
    const std::vector<std::string_view> pieces =
        cut_into_pieces(std::string_view(plain).substr(0, plain.rfind('\n') + 1), threads);
    ASSERT_GE(pieces.size(), 4u);
    for (std::size_t k = 1; k < pieces.size(); ++k) {
      const std::size_t cut = static_cast<std::size_t>(pieces[k].data() - plain.data());
      const std::size_t first = plain.find("\n(show ", cut - 1) + 1;
      const std::size_t before = plain.rfind("\n(show ", cut - 2) + 1;
      ASSERT_LT(first, cut + pieces[k].size());
      exactly_at_a_cut += first == cut;
      for (const std::size_t line : {first, before}) {
        std::string bytes = plain;
        bytes[bytes.find("((", line) + 2] = 'x';  // "((x) ...": no such object
        const LoadResult serial = load_rcg_bytes(bytes, {}, 1);
        ASSERT_TRUE(serial.error);
        EXPECT_EQ(serial.error->byte_offset, line);
        expect_same_load(serial, load_rcg_bytes(bytes, {}, threads),
                         std::to_string(threads) + " threads, piece " + std::to_string(k) +
                             ", show at byte " + std::to_string(line));
      }
    }
  }
  EXPECT_GT(exactly_at_a_cut, 0);
}

// A big text in memory is shared out once, yet progress still advances while it loads.
TEST(RcgParallel, ProgressAdvancesDuringAWholeTextLoad) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game1_v6.rcg.gz"));
  for (unsigned threads : {1u, 2u}) {
    std::vector<std::uint64_t> done;
    const LoadResult r = load_rcg_bytes(plain, [&](std::uint64_t d, std::uint64_t total) {
      EXPECT_EQ(total, plain.size());
      done.push_back(d);
    }, threads);
    ASSERT_FALSE(r.error) << r.error->message;
    ASSERT_FALSE(done.empty());
    EXPECT_TRUE(std::is_sorted(done.begin(), done.end())) << threads << " threads";
    EXPECT_EQ(done.back(), plain.size());
    const auto between = std::count_if(done.begin(), done.end(), [&](std::uint64_t d) {
      return d > plain.size() / 10 && d < plain.size() * 9 / 10;
    });
    EXPECT_GE(between, 10) << threads << " threads";  // steps of at most ~1 MB through 30 MB
  }
}

}  // namespace
}  // namespace monitor
