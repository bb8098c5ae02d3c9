// A timeline with a memory bound (Timeline::set_memory_bound): real shows spilled to disk
// and read back equal a timeline without a bound, show by show; memory stays bounded while
// the history grows; readers scanning old shows while the writer spills see no torn data;
// a spill file that cannot be made or written leaves every show in memory, said once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "monitor/message_decoder.h"
#include "monitor/rcg_reader.h"
#include "monitor/show_store.h"
#include "monitor/spill_chunk.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

constexpr const char* kGame1 = "game1_monitor_v5.bin.gz";

void feed(Timeline& t, const std::vector<std::string>& datagrams) {
  for (const std::string& d : datagrams) apply_datagram(d, t);
}

MemoryBound shows_bound(std::size_t shows, std::string dir = {}) { return {shows, 0, std::move(dir)}; }

// Everything a reader can ask about the shows, for every index and every cycle.
void expect_same_shows(const Timeline& bounded, const Timeline& plain) {
  ASSERT_EQ(bounded.size(), plain.size());
  const std::size_t n = plain.size();
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(bounded.key(i), plain.key(i)) << "show " << i;
    ASSERT_EQ(bounded.world(i), plain.world(i)) << "show " << i;
    const ShowKey k = plain.key(i);
    ASSERT_EQ(bounded.index_of(k.cycle, k.sub_step), plain.index_of(k.cycle, k.sub_step)) << "show " << i;
  }
  // Backwards and scattered too: spilled chunks come back in any order through the cache.
  std::mt19937 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const std::size_t i = rng() % n;
    ASSERT_EQ(bounded.world(i), plain.world(i)) << "show " << i;
  }
  for (std::size_t i = n; i-- > 0;) ASSERT_EQ(bounded.world(i), plain.world(i)) << "show " << i;
  const int last = plain.key(n - 1).cycle;
  for (int c = -1; c <= last + 1; ++c) {
    ASSERT_EQ(bounded.index_of(c), plain.index_of(c)) << "cycle " << c;
    ASSERT_EQ(bounded.index_at_or_after(c), plain.index_at_or_after(c)) << "cycle " << c;
  }
  EXPECT_EQ(bounded.play_mode_changes(), plain.play_mode_changes());
  EXPECT_EQ(bounded.score_changes(), plain.score_changes());
  EXPECT_EQ(bounded.player_type_changes(), plain.player_type_changes());
  EXPECT_EQ(bounded.uncompact_show_count(), plain.uncompact_show_count());
}

// A live capture through apply_datagram (append_show): 512 shows in memory, 8,804 spilled.
TEST(TimelineBound, SpilledLiveShowsReadBackExactly) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  const auto datagrams = test::capture_datagrams(kGame1);
  Timeline plain, bounded;
  bounded.set_memory_bound(shows_bound(512));
  feed(plain, datagrams);
  feed(bounded, datagrams);
  ASSERT_EQ(plain.size(), 9316u);
  const StorageStats before = bounded.storage_stats();
  EXPECT_EQ(before.status, "");
  EXPECT_EQ(before.shows_spilled, 8704u);  // whole chunks of 256 older than the last 512
  EXPECT_EQ(before.shows_in_memory, 612u);
  EXPECT_GT(before.spill_file_bytes, 0u);
  expect_same_shows(bounded, plain);
  EXPECT_GT(bounded.storage_stats().chunk_reads, 34u);  // every spilled chunk, some twice
  EXPECT_EQ(bounded.messages(), plain.messages());
  EXPECT_EQ(bounded.params(), plain.params());
}

// A bound set once the shows are in spills them at once.
TEST(TimelineBound, ABoundSetLateSpillsWhatIsAlreadyThere) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  const auto datagrams = test::capture_datagrams(kGame1);
  Timeline plain, late;
  feed(plain, datagrams);
  feed(late, datagrams);
  const std::size_t before = late.memory_bytes();
  late.set_memory_bound(shows_bound(1000));
  EXPECT_EQ(late.storage_stats().shows_spilled, 8192u);
  EXPECT_LT(late.memory_bytes(), before / 4);
  expect_same_shows(late, plain);
}

// The log path: show lines packed straight into the store (append_show_line) and, on
// helper threads, against the decoder's own dictionaries (append_packed, whose index into
// the timeline must start afresh with each new generation of dictionaries).
TEST(TimelineBound, SpilledLogShowsReadBackExactly) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  const std::string bytes = test::read_file(test::fixture_path("game1_v6.rcg.gz"));
  for (unsigned threads : {1u, 2u}) {
    const LoadResult plain = load_rcg_bytes(bytes, {}, threads);
    ASSERT_FALSE(plain.error.has_value());
    auto bounded = std::make_shared<Timeline>();
    bounded->set_memory_bound(shows_bound(700));
    const LoadResult load = load_rcg_bytes_into(bytes, bounded, {}, threads);
    ASSERT_FALSE(load.error.has_value());
    EXPECT_EQ(bounded->storage_stats().status, "");
    EXPECT_GT(bounded->storage_stats().shows_spilled, 8000u);
    expect_same_shows(*bounded, *plain.timeline);
    EXPECT_EQ(bounded->messages(), plain.timeline->messages());
    EXPECT_EQ(bounded->params(), plain.timeline->params());
  }
}

// Three games' worth of real shows (game1 three times, its cycles shifted past the last):
// the bounded timeline's memory_bytes() stays under a fixed ceiling while the total grows
// and the unbounded one's grows with it.
TEST(TimelineBound, MemoryStaysBoundedWhileTheHistoryGrows) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  Timeline source;
  feed(source, test::capture_datagrams(kGame1));
  std::vector<model::WorldState> worlds;
  for (std::size_t i = 0; i < source.size(); ++i) worlds.push_back(source.world(i));
  constexpr std::size_t kBound = 1024;
  Timeline plain, bounded;
  bounded.set_memory_bound(shows_bound(kBound));
  // The shows in memory (the bound, the chunk being filled, one chunk more before it
  // spills), the 4 cached spilled chunks, at most 3 generations of dictionaries of at least
  // 2,048 shows each (~0.3 MB each on game1), the keys (8 bytes a show) and fixed tables.
  constexpr std::size_t kShowBytes = sizeof(detail::PackedShow);
  const auto ceiling = [&](std::size_t shows) {
    return (kBound + 512) * kShowBytes + 4 * 256 * kShowBytes + 3 * (1u << 20) + 8 * shows + (1u << 20);
  };
  std::size_t peak = 0;
  for (int round = 0; round < 3; ++round) {
    for (model::WorldState w : worlds) {
      w.cycle += round * 10000;
      plain.append_show(w);
      bounded.append_show(w);
      if (bounded.size() % 97 == 0) {
        bounded.world(bounded.size() / 3);  // a reader seeking back fills the cache
        peak = std::max(peak, bounded.memory_bytes());
        ASSERT_LE(bounded.memory_bytes(), ceiling(bounded.size())) << "at show " << bounded.size();
      }
    }
  }
  ASSERT_EQ(bounded.size(), 3 * worlds.size());
  EXPECT_EQ(bounded.storage_stats().status, "");
  EXPECT_GT(plain.memory_bytes(), 3 * peak);
  std::printf("memory_bytes after %zu shows: bounded %.2f MB (peak %.2f MB), unbounded %.2f MB\n",
              bounded.size(), bounded.memory_bytes() / 1048576.0, peak / 1048576.0, plain.memory_bytes() / 1048576.0);
  for (std::size_t i = 0; i < bounded.size(); i += 61) ASSERT_EQ(bounded.world(i), plain.world(i)) << "show " << i;
}

// The writer spills (a chunk about every 256 shows) while two readers read the shows around
// the spill frontier, where a chunk's memory is swapped out under them, and one scans the
// whole history: every show read equals the one appended. Run under ThreadSanitizer too.
TEST(TimelineBound, ReadersSeeNoTornShowsWhileTheWriterSpills) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  const auto datagrams = test::capture_datagrams(kGame1);
  Timeline plain;
  feed(plain, datagrams);
  std::vector<model::WorldState> expected;
  for (std::size_t i = 0; i < plain.size(); ++i) expected.push_back(plain.world(i));
  constexpr std::size_t kBound = 300;
  Timeline live;
  live.set_memory_bound(shows_bound(kBound));
  std::atomic<bool> done{false};
  std::atomic<long> mismatches{0}, reads{0};
  const auto check = [&](std::size_t i) {
    if (!(live.world(i) == expected[i]) || !(live.key(i) == plain.key(i))) ++mismatches;
    ++reads;
  };
  std::vector<std::thread> readers;
  for (int k = 0; k < 2; ++k) {
    readers.emplace_back([&, k] {
      std::size_t step = 0;
      while (!done.load()) {
        const std::size_t n = live.size();
        if (n <= kBound + 300) continue;
        check(n - kBound - 1 - (step++ * 7 + k * 131) % 300);  // the chunk about to spill, or just spilled
      }
    });
  }
  readers.emplace_back([&] {
    std::size_t i = 0;
    while (!done.load()) {
      const std::size_t n = live.size();
      if (n == 0) continue;
      check(i++ % n);
      live.index_at_or_after(live.key(i % n).cycle);
    }
  });
  feed(live, datagrams);
  done = true;
  for (auto& r : readers) r.join();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(live.storage_stats().status, "");
  EXPECT_EQ(live.storage_stats().shows_spilled, 8960u);
  std::printf("%ld reads while the writer spilled\n", reads.load());
}

// A directory that cannot hold the spill file (here a plain file): nothing is spilled, the
// status says why, once, and every show stays in memory, readable as ever.
TEST(TimelineBound, AnUnwritableSpillDirKeepsEveryShowInMemory) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  const std::filesystem::path not_a_dir = std::filesystem::temp_directory_path() / "fieldlens-not-a-dir";
  { std::ofstream(not_a_dir) << "x"; }
  const auto datagrams = test::capture_datagrams(kGame1);
  Timeline plain, bounded;
  bounded.set_memory_bound(shows_bound(512, not_a_dir.string()));
  feed(plain, datagrams);
  feed(bounded, datagrams);
  std::filesystem::remove(not_a_dir);
  const StorageStats s = bounded.storage_stats();
  EXPECT_EQ(s.shows_spilled, 0u);
  EXPECT_EQ(s.shows_in_memory, plain.size());
  EXPECT_NE(s.status.find("cannot make a spill file in " + not_a_dir.string()), std::string::npos) << s.status;
  EXPECT_NE(s.status.find("Not a directory"), std::string::npos) << s.status;
  EXPECT_GE(bounded.memory_bytes(), plain.memory_bytes() * 9 / 10);
  expect_same_shows(bounded, plain);
}

// The disk fills up part way (a file size limit of 200 KB: the third chunk's write fails
// with EFBIG): the chunks already out stay readable, the rest stays in memory. Run in a
// child process, so the limit touches nothing else; 0 when all was as it should be.
int spill_into_a_disk_that_fills_up(const std::vector<std::string>& datagrams) {
  ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
  const rlimit limit{200 * 1024, 200 * 1024};
  ::setrlimit(RLIMIT_FSIZE, &limit);
  Timeline plain, bounded;
  bounded.set_memory_bound(shows_bound(256));
  feed(plain, datagrams);
  feed(bounded, datagrams);
  const StorageStats s = bounded.storage_stats();
  bool same = bounded.size() == plain.size();
  for (std::size_t i = 0; same && i < plain.size(); ++i) same = bounded.world(i) == plain.world(i);
  const bool said =
      s.status.find("writing the spill file") != std::string::npos && s.status.find("too large") != std::string::npos;
  std::fprintf(stderr, "spilled %zu, in memory %zu, status: %s\n", s.shows_spilled, s.shows_in_memory,
               s.status.c_str());
  return same && said && s.shows_spilled > 0 && s.shows_in_memory > 8000 ? 0 : 1;
}

TEST(TimelineBound, ADiskThatFillsUpKeepsTheRestInMemory) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  const auto datagrams = test::capture_datagrams(kGame1);
  EXPECT_EXIT(std::exit(spill_into_a_disk_that_fills_up(datagrams)), ::testing::ExitedWithCode(0),
              "spilled [1-9][0-9]*, in memory");
}

// game2 (send_comms on) has 34,130 messages: a bound of 1,000 keeps the last 1,000, counts
// the rest as dropped, and numbers stay those of the whole stream (messages_from).
TEST(TimelineBound, MessagesPastTheirBoundAreDroppedAndCounted) {
  FIELDLENS_REQUIRE_FIXTURE("game2_monitor_v4.bin.gz");
  const auto datagrams = test::capture_datagrams("game2_monitor_v4.bin.gz");
  Timeline plain, bounded;
  bounded.set_memory_bound({0, 1000, {}});
  feed(plain, datagrams);
  feed(bounded, datagrams);
  const auto all = plain.messages();
  ASSERT_EQ(all.size(), 34130u);
  EXPECT_EQ(bounded.message_count(), all.size());
  EXPECT_EQ(bounded.storage_stats().messages_dropped, all.size() - 1000);
  const std::vector<ServerMessage> last(all.end() - 1000, all.end());
  EXPECT_EQ(bounded.messages(), last);
  EXPECT_EQ(bounded.messages_from(0), last);  // from before the kept ones: all that is kept
  EXPECT_EQ(bounded.messages_from(all.size() - 10), std::vector<ServerMessage>(all.end() - 10, all.end()));
  EXPECT_TRUE(bounded.messages_from(all.size()).empty());
  EXPECT_LT(bounded.memory_bytes() + 2'000'000, plain.memory_bytes());
  EXPECT_EQ(bounded.player_type_changes(), plain.player_type_changes());
}

// A spilled chunk's bytes, cut short or with any one byte changed, are either refused or
// decode to tables every record's indices fall inside: a damaged spill file cannot make a
// read go out of bounds.
TEST(TimelineBound, DamagedSpilledChunksAreRefusedOrStayInBounds) {
  FIELDLENS_REQUIRE_FIXTURE(kGame1);
  Timeline source;
  feed(source, test::capture_datagrams(kGame1));
  detail::ShowStore store;
  std::vector<detail::PackedShow> records;
  for (std::size_t i = 4096; i < 4096 + 256; ++i) {
    detail::PackedShow r{};
    ASSERT_TRUE(store.pack(source.world(i), r));
    r.cycle = source.world(i).cycle;  // the header's key is the timeline's to fill
    records.push_back(r);
  }
  std::size_t raw = 0;
  const std::vector<std::byte> blob = detail::encode_spill_chunk(records, store, raw);
  ASSERT_FALSE(blob.empty());
  EXPECT_LT(blob.size() * 2, raw);  // the transposed records deflate well
  std::string error;
  const auto back = detail::decode_spill_chunk(blob, raw, error);
  ASSERT_TRUE(back.has_value()) << error;
  for (std::size_t k = 0; k < records.size(); ++k)
    ASSERT_EQ(detail::unpack_show(back->shows[k], *back), source.world(4096 + k)) << k;
  EXPECT_FALSE(detail::decode_spill_chunk(std::span(blob).first(blob.size() / 2), raw, error));
  EXPECT_FALSE(detail::decode_spill_chunk(blob, raw + 1, error));
  int refused = 0;
  for (std::size_t at = 0; at < blob.size(); at += 97) {
    std::vector<std::byte> bad = blob;
    bad[at] ^= std::byte{0x5a};
    const auto chunk = detail::decode_spill_chunk(bad, raw, error);
    if (!chunk) {
      ++refused;
      continue;
    }
    for (const detail::PackedShow& r : chunk->shows)
      if (!(r.flags & detail::PackedShow::kWhole)) detail::unpack_show(r, *chunk);  // in bounds, checked
  }
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace monitor
