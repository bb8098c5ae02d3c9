// End-to-end fuzzing of the commands, not only of the parsers: copies of real logs cut at
// random and with 1-40 random byte flips (issue #13's damage), some with hostile team names
// and messages too, through `info --json`, `info`, `decide --json --save-scene` and `render`
// in-process. None may throw, crash or hang; each gives valid JSON (parsed back) or a clear
// error, naming the line and byte offset of a fault, with nothing a terminal would act on.
// Deterministic (fixed seed) and bounded (a few seconds); skipped without the fixtures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "app/cli/decide_command.h"
#include "app/cli/info_command.h"
#include "app/cli/render_command.h"
#include "app/scene/scene_file.h"
#include "monitor/rcg_reader.h"
#include "tests/support/fixture_files.h"
#include "tests/support/hostile_log.h"
#include "tests/support/in_process_command.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using fieldlens::test::terminal_fault;

using Output = fieldlens::test::CommandOutput;
using fieldlens::test::run_command;

struct Source {
  std::string name;
  std::string text;
};

class CommandFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string game4 = fieldlens::test::gunzip_file(FIELDLENS_FIXTURES_DIR "/game4_short_v6.rcg.gz");
    const std::string game1 = fieldlens::test::gunzip_file(FIELDLENS_FIXTURES_DIR "/game1_v6.rcg.gz");
    if (game4.empty() || game1.empty()) return;
    sources_.push_back({"game4_short", game4});
    // A slice: the header, params, types and the first ~1000 shows (about 3.4 MB).
    sources_.push_back({"game1_slice", game1.substr(0, 3'400'000)});
    dir_ = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "command_fuzz" / std::to_string(::getpid());
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void SetUp() override {
    if (sources_.empty()) GTEST_SKIP() << "fixtures absent: game4_short_v6.rcg.gz / game1_v6.rcg.gz in "
                                       << FIELDLENS_FIXTURES_DIR;
  }
  static inline std::vector<Source> sources_;
  static inline fs::path dir_;
};

// A fault's message names its line and byte; the JSON carries both.
void expect_fault_named(const json& j, const std::string& err, const std::string& what) {
  ASSERT_TRUE(j.contains("error")) << what << "\n" << err;
  const auto line = j["error"]["line"].get<std::uint64_t>();
  const auto byte = j["error"]["byte_offset"].get<std::uint64_t>();
  EXPECT_GE(line, 1u) << what;
  const std::string named = "line " + std::to_string(line) + " (byte " + std::to_string(byte) + ")";
  EXPECT_NE(err.find(named), std::string::npos) << what << ": " << err;
}

TEST_F(CommandFuzz, DamagedLogsGiveJsonOrAClearErrorInEveryCommand) {
  constexpr int kCopiesPerSource = 24;
  constexpr int kRenderEvery = 4;  // a headless frame costs more than the rest together
  std::mt19937_64 rng(13);
  int faults = 0, rendered = 0, decided = 0;
  for (const Source& source : sources_) {
    const std::string hostile = fieldlens::test::hostile_strings_log(source.text);
    for (int k = 0; k < kCopiesPerSource; ++k) {
      const std::string what = source.name + " copy " + std::to_string(k);
      const std::string log = (dir_ / (source.name + ".rcg")).string();
      std::ofstream(log, std::ios::binary | std::ios::trunc)
          << fieldlens::test::cut_and_flip(k % 2 ? hostile : source.text, rng);

      // info --json: always a JSON summary; with a fault, exit 1 and the fault named.
      const Output info = run_command(fieldlens::cli::InfoOptions{log, true}, fieldlens::cli::run_info);
      ASSERT_TRUE(info.code == 0 || info.code == 1) << what << ": " << info.code << " " << info.err;
      json summary;
      ASSERT_NO_THROW(summary = json::parse(info.out)) << what << ": " << info.out.substr(0, 300);
      if (info.code == 1) {
        ++faults;
        expect_fault_named(summary, info.err, what);
      }
      EXPECT_EQ(terminal_fault(info.out), "") << what;
      EXPECT_EQ(terminal_fault(info.err), "") << what;

      // info as text.
      const Output text = run_command(fieldlens::cli::InfoOptions{log, false}, fieldlens::cli::run_info);
      EXPECT_EQ(text.code, info.code) << what;
      EXPECT_EQ(terminal_fault(text.out), "") << what;

      // Ask decide and render for a cycle the copy still holds (its shows may hold flipped
      // numbers the parser took), or, every third copy, for one it may not (the error path).
      const monitor::LoadResult loaded = monitor::load_rcg_file(log);
      const monitor::Timeline& t = *loaded.timeline;
      const int cycle = k % 3 == 2 || t.empty() ? 150 : t.key(t.size() / 2).cycle;

      // decide --json --save-scene: JSON and a loadable scene, or one clear line on err.
      fieldlens::cli::DecideOptions d;
      d.log_path = log;
      d.cycle = std::to_string(cycle);
      d.json = true;
      d.save_scene = (dir_ / (source.name + "_scene.json")).string();
      fs::remove(d.save_scene);
      const Output decide = run_command(d, fieldlens::cli::run_decide);
      EXPECT_EQ(terminal_fault(decide.out), "") << what;
      EXPECT_EQ(terminal_fault(decide.err), "") << what;
      if (decide.code == 0) {
        ++decided;
        json decisions;
        EXPECT_NO_THROW(decisions = json::parse(decide.out)) << what << ": " << decide.out.substr(0, 300);
        const auto scene = fieldlens::scene::load_scene_file(d.save_scene);
        EXPECT_TRUE(scene) << what << ": " << (scene ? "" : scene.error());
      } else {
        EXPECT_TRUE(decide.code == 1 || decide.code == 2) << what << ": " << decide.code;
        EXPECT_EQ(decide.out, "") << what;
        EXPECT_EQ(decide.err.rfind("fieldlens decide: ", 0), 0u) << what << ": " << decide.err;
        if (info.code == 1 && decide.code == 1) {  // the fault hid the cycle: it is named
          EXPECT_NE(decide.err.find("(byte "), std::string::npos) << what << ": " << decide.err;
        }
      }

      // render: a PNG or a clear error.
      if (k % kRenderEvery == 0) {
        fieldlens::cli::RenderOptions r;
        r.log_path = log;
        r.cycle = cycle;
        r.size = "320x200";
        r.out = (dir_ / (source.name + ".png")).string();
        fs::remove(r.out);
        const Output render = run_command(r, fieldlens::cli::run_render);
        if (render.code == 1 && render.err.find("no headless OpenGL") != std::string::npos) continue;
        EXPECT_TRUE(render.code >= 0 && render.code <= 2) << what << ": " << render.code;
        EXPECT_EQ(render.code == 0, fs::exists(r.out)) << what << ": " << render.err;
        rendered += render.code == 0;
        EXPECT_EQ(terminal_fault(render.out), "") << what;
        EXPECT_EQ(terminal_fault(render.err), "") << what;
      }
    }
  }
  // The damage is real: most copies fault, and some still decide and draw.
  EXPECT_GT(faults, kCopiesPerSource);
  EXPECT_GT(decided, 0);
  RecordProperty("faults", faults);
  RecordProperty("decided", decided);
  RecordProperty("rendered", rendered);
}

// `info` counts the shows by their cycles; `info --full` decodes them: on the real logs,
// and on copies cut short, they print the same summary (the text's last line aside, which
// gives the time and, with --full, the timeline's memory) and the same fault.
TEST_F(CommandFuzz, InfoPrintsWhatItsFullDecodePrints) {
  std::mt19937_64 rng(14);
  for (const Source& source : sources_) {
    for (int k = 0; k < 4; ++k) {
      const std::string log = (dir_ / (source.name + "_info.rcg")).string();
      const std::size_t keep = k == 0 ? source.text.size() : source.text.size() / 2 + rng() % (source.text.size() / 2);
      std::ofstream(log, std::ios::binary | std::ios::trunc) << source.text.substr(0, keep);
      const std::string what = source.name + " cut at " + std::to_string(keep);
      for (const bool as_json : {true, false}) {
        fieldlens::cli::InfoOptions counted{log, as_json}, decoded{log, as_json};
        decoded.full = true;
        Output a = run_command(counted, fieldlens::cli::run_info);
        Output b = run_command(decoded, fieldlens::cli::run_info);
        EXPECT_EQ(a.code, b.code) << what;
        EXPECT_EQ(a.err, b.err) << what;
        if (as_json) {
          json ja = json::parse(a.out), jb = json::parse(b.out);
          ja.erase("load_seconds");
          jb.erase("load_seconds");
          EXPECT_EQ(ja, jb) << what;
        } else {
          a.out.erase(a.out.find("\nloaded in:"));
          b.out.erase(b.out.find("\nloaded in:"));
          EXPECT_EQ(a.out, b.out) << what;
        }
      }
    }
  }
}

}  // namespace
