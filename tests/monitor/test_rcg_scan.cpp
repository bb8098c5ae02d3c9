// `fieldlens info`'s reading (scan_rcg_file): the summary the full load gives, from shows
// counted by their cycles, and the loader's own faults wherever a fault is outside a show's
// positions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

namespace fs = std::filesystem;
using test::fixture_path;

// A file of `bytes` in a directory of this process's own.
class ScanFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fieldlens_rcg_scan_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file_of(const std::string& bytes, const std::string& name = "log.rcg") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
  }
  fs::path dir_;
};

struct Read {
  LoadResult load;
  LogSummary summary;
};
Read scan(const std::string& path) {
  ShowCycles cycles;
  LoadResult r = scan_rcg_file(path, cycles);
  const LogSummary s = summarize(*r.timeline, cycles);
  return {std::move(r), s};
}
Read full(const std::string& path) {
  LoadResult r = load_rcg_file(path);
  const LogSummary s = summarize(*r.timeline);
  return {std::move(r), s};
}

void expect_same_reading(const Read& scanned, const Read& loaded, const std::string& what) {
  EXPECT_EQ(scanned.summary, loaded.summary) << what;
  EXPECT_EQ(scanned.load.log_version, loaded.load.log_version) << what;
  EXPECT_EQ(scanned.load.gzip, loaded.load.gzip) << what;
  ASSERT_EQ(scanned.load.error.has_value(), loaded.load.error.has_value())
      << what << ": " << (loaded.load.error ? loaded.load.error->message : scanned.load.error->message);
  if (loaded.load.error) {
    EXPECT_EQ(scanned.load.error->message, loaded.load.error->message) << what;
    EXPECT_EQ(scanned.load.error->line, loaded.load.error->line) << what;
    EXPECT_EQ(scanned.load.error->byte_offset, loaded.load.error->byte_offset) << what;
  } else {
    EXPECT_EQ(scanned.load.text_bytes, loaded.load.text_bytes) << what;
  }
}

TEST_F(ScanFiles, RealGamesGiveTheFullLoadsSummaryWithNoShowDecoded) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  // Plain (mapped) and gzip (inflated whole); the whole game1 (139 play modes, 9 goals).
  const std::vector<std::string> paths = {
      fixture_path("game4_short_v6.rcg.gz"),
      file_of(test::gunzip_file(fixture_path("game4_short_v6.rcg.gz")), "game4.rcg"),
      file_of(test::gunzip_file(fixture_path("game1_v6.rcg.gz")), "game1.rcg")};
  for (const std::string& path : paths) {
    const Read scanned = scan(path), loaded = full(path);
    ASSERT_FALSE(loaded.load.error) << path;
    expect_same_reading(scanned, loaded, path);
    EXPECT_EQ(scanned.load.timeline->size(), 0u) << path << ": every show is in the log's layout";
    EXPECT_GT(scanned.summary.shows, 150u) << path;
  }
}

// Random cuts (a log still being written: a show line cut short stays unbalanced) and byte
// flips outside the show lines, on a show line's brackets or on its cycle: the same fault
// at the same line and byte, and the same summary of what came before it.
TEST_F(ScanFiles, CutsAndFlipsOutsideShowPositionsFailAsTheLoaderDoes) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  std::vector<std::size_t> outside;  // bytes a flip may hit
  for (std::size_t at = 0; at < plain.size();) {
    const std::size_t end = std::min(plain.find('\n', at), plain.size());
    const bool show = plain.compare(at, 6, "(show ") == 0;
    for (std::size_t i = at; i < end; ++i) {
      const char c = plain[i];
      const bool cycle_digit = show && i < at + 16 && c >= '0' && c <= '9';
      if (!show || c == '(' || c == ')' || cycle_digit) outside.push_back(i);
    }
    at = end + 1;
  }
  std::mt19937_64 rng(16);
  int faults = 0;
  for (int k = 0; k < 48; ++k) {
    std::string bytes = plain.substr(0, plain.size() / 10 + rng() % (plain.size() - plain.size() / 10));
    if (k % 2 == 1) {
      std::size_t at = outside[rng() % outside.size()];
      while (at >= bytes.size()) at = outside[rng() % outside.size()];
      bytes[at] = static_cast<char>(rng());
    }
    const std::string path = file_of(bytes);
    const Read scanned = scan(path), loaded = full(path);
    faults += loaded.load.error.has_value();
    expect_same_reading(scanned, loaded, "copy " + std::to_string(k));
  }
  EXPECT_GT(faults, 24) << "most copies should fault";
}

// The known limit: a fault inside a show's positions is not seen, the show is counted.
// Every reader of positions (--full, the window, render, decide, analyse) names it.
TEST_F(ScanFiles, AFaultInsideAShowsPositionsIsLeftToTheFullLoad) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::size_t show = plain.find("(show 150 ((b) ");
  ASSERT_NE(show, std::string::npos);
  const std::size_t digit = plain.find_first_of("0123456789", show + 15);
  plain[digit] = 'x';  // the ball's x
  const std::string path = file_of(plain);
  const Read scanned = scan(path), loaded = full(path);
  ASSERT_TRUE(loaded.load.error);
  EXPECT_EQ(loaded.summary.last_cycle, 149);
  EXPECT_FALSE(scanned.load.error);
  EXPECT_EQ(scanned.summary, full(fixture_path("game4_short_v6.rcg.gz")).summary);
}

TEST_F(ScanFiles, AMissingFileAndAnEmptyOneAreTheLoadersErrors) {
  for (const std::string& path : {(dir_ / "absent.rcg").string(), file_of("", "empty.rcg")}) {
    const Read scanned = scan(path), loaded = full(path);
    ASSERT_TRUE(loaded.load.error) << path;
    expect_same_reading(scanned, loaded, path);
  }
}

}  // namespace
}  // namespace monitor
