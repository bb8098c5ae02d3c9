// `fieldlens record` run as a process against the loopback peer playing a real capture:
// the written log loads back with the same shows; Ctrl+C still closes the gzip file;
// bad HOST:PORT is a usage error; no server with --timeout gives up with exit 1; a second
// game on the same port goes to its own log (or ends the recording with --split never).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "monitor/game_boundary.h"
#include "tests/support/capture_file.h"
#include "monitor/message_decoder.h"
#include "monitor/monitor_client.h"
#include "monitor/rcg_reader.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

extern char** environ;

namespace monitor {
namespace {

using namespace std::chrono_literals;
using testing::fixture_path;
using testing::LoopbackServer;
using testing::wait_until;

struct Child {
  pid_t pid = -1;
  std::string stderr_path;
};

// Starts the fieldlens binary with `args`, its stderr into a file.
Child spawn_fieldlens(const std::vector<std::string>& args, const std::string& stderr_path) {
  std::vector<std::string> argv_s{FIELDLENS_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  Child child{-1, stderr_path};
  if (posix_spawn(&child.pid, FIELDLENS_EXE, &actions, nullptr, argv.data(), environ) != 0)
    child.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return child;
}

// Exit code, or -1 if it did not end within the timeout (then it is killed).
int wait_exit(const Child& child, std::chrono::milliseconds timeout) {
  int status = 0;
  const bool ended = wait_until([&] { return waitpid(child.pid, &status, WNOHANG) == child.pid; }, timeout);
  if (!ended) {
    kill(child.pid, SIGKILL);
    waitpid(child.pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RecordCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fieldlens_record_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

std::optional<std::vector<CaptureRecord>> game4() {
  const auto p = fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!p) return std::nullopt;
  return load_capture(*p).records;
}

std::unique_ptr<Timeline> decoded(const std::vector<CaptureRecord>& records, std::size_t count) {
  auto t = std::make_unique<Timeline>();
  for (std::size_t i = 0; i < count && i < records.size(); ++i) apply_datagram(records[i].bytes, *t);
  return t;
}

void expect_same_shows(const Timeline& got, const Timeline& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got.key(i), want.key(i)) << "show " << i;
    ASSERT_EQ(got.world(i), want.world(i)) << "show " << i << " cycle " << want.key(i).cycle;
  }
}

TEST_F(RecordCommand, RecordsAGameToTimeOverAndTheLogLoadsBack) {
  auto records = game4();
  if (!records) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 not found";
  // The capture holds 10 time_over shows at cycle 200; the recorder stops at the first.
  std::size_t through_first_time_over = records->size();
  for (std::size_t i = 0; i < records->size(); ++i)
    if ((*records)[i].bytes.starts_with("(show 200 (pm 2)")) {
      through_first_time_over = i + 1;
      break;
    }
  ASSERT_LT(through_first_time_over, records->size());
  const auto want_ptr = decoded(*records, through_first_time_over);
  const Timeline& want = *want_ptr;
  LoopbackServer server(*records);
  ASSERT_TRUE(server.start());
  const std::string out = path("game4.rcg.gz");
  const Child child = spawn_fieldlens(
      {"record", "--connect", "127.0.0.1:" + std::to_string(server.init_endpoint().port), "--out", out},
      path("stderr.txt"));
  ASSERT_GT(child.pid, 0);
  EXPECT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  const std::string said = read_text(child.stderr_path);
  EXPECT_NE(said.find("time_over"), std::string::npos) << said;

  const LoadResult log = load_rcg_file(out);
  ASSERT_FALSE(log.error) << log.error->message;
  EXPECT_TRUE(log.gzip);
  EXPECT_EQ(log.log_version, 6);
  expect_same_shows(*log.timeline, want);
  const GameParams got_params = log.timeline->params(), want_params = want.params();
  EXPECT_EQ(got_params.player_types.size(), want_params.player_types.size());
  EXPECT_EQ(got_params.server, want_params.server);
  EXPECT_EQ(got_params.player, want_params.player);
  EXPECT_TRUE(got_params == want_params);
  // The recorder said goodbye.
  EXPECT_TRUE(server.wait_for_received(
      [](auto& got) { return !got.empty() && got.back().text == std::string("(dispbye)\0", 10); }, 5s));
}

TEST_F(RecordCommand, StopsAfterNCycles) {
  auto records = game4();
  if (!records) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 not found";
  LoopbackServer server(*records);
  ASSERT_TRUE(server.start());
  const std::string out = path("first.rcg");
  const Child child = spawn_fieldlens({"record", "--connect",
                                       "127.0.0.1:" + std::to_string(server.init_endpoint().port),
                                       "--out", out, "--cycles", "30"},
                                      path("stderr.txt"));
  ASSERT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  const LoadResult log = load_rcg_file(out);
  ASSERT_FALSE(log.error) << log.error->message;
  EXPECT_FALSE(log.gzip);
  // 30 distinct cycles: 0 (before kick-off, repeated) to 29. The whole game may have
  // arrived, but the log ends at the first show of cycle 29.
  std::size_t through = 0;
  for (std::size_t i = 0; i < records->size() && through == 0; ++i)
    if ((*records)[i].bytes.starts_with("(show 29 ")) through = i + 1;
  ASSERT_GT(through, 0u);
  expect_same_shows(*log.timeline, *decoded(*records, through));
}

// --version 2: the binary stream (game1's v2 capture) goes into the text log and loads back
// with the same shows, the binary values kept exactly (they print as shortest round trips).
TEST_F(RecordCommand, RecordsABinaryV2StreamAndTheLogLoadsBack) {
  const auto p = fixture_path("game1_monitor_v2_first300.bin.gz");
  if (!p) GTEST_SKIP() << "fixture game1_monitor_v2_first300 not found";
  const auto records = load_capture(*p).records;
  LoopbackServer server(records);
  ASSERT_TRUE(server.start());
  const std::string out = path("v2.rcg");
  // Cycles 0..300 are 301 distinct ones: the log ends at the first show of cycle 300.
  const Child child = spawn_fieldlens({"record", "--connect",
                                       "127.0.0.1:" + std::to_string(server.init_endpoint().port),
                                       "--out", out, "--version", "2", "--cycles", "301"},
                                      path("stderr.txt"));
  ASSERT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  EXPECT_TRUE(server.wait_for_received(
      [](auto& got) { return !got.empty() && got.front().text == std::string("(dispinit version 2)\0", 21); }, 5s));
  const LoadResult log = load_rcg_file(out);
  ASSERT_FALSE(log.error) << log.error->message;
  std::size_t through = 0;
  const auto all = decoded(records, records.size());
  for (std::size_t i = 0; i < all->size() && through == 0; ++i)
    if (all->key(i).cycle == 300) through = i + 1;
  ASSERT_GT(through, 0u);
  const auto want = decoded(records, 20 + through);  // 20 init records, then the shows
  ASSERT_EQ(want->size(), through);
  expect_same_shows(*log.timeline, *want);
  EXPECT_TRUE(log.timeline->params() == want->params());
}

TEST_F(RecordCommand, CtrlCStillClosesTheGzipFile) {
  auto records = game4();
  if (!records) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 not found";
  LoopbackServer server(*records);
  server.pause_at(150);  // mid-game, then silence: the recorder waits
  ASSERT_TRUE(server.start());
  const std::string out = path("cut.rcg.gz");
  const Child child = spawn_fieldlens(
      {"record", "--connect", "127.0.0.1:" + std::to_string(server.init_endpoint().port), "--out", out},
      path("stderr.txt"));
  ASSERT_GT(child.pid, 0);
  ASSERT_TRUE(server.wait_for_sent(150, 20s));
  // Let the recorder write what it has before it is interrupted.
  ASSERT_TRUE(wait_until([&] { return read_text(child.stderr_path).find("shows") != std::string::npos; }, 10s))
      << read_text(child.stderr_path);
  kill(child.pid, SIGINT);
  EXPECT_EQ(wait_exit(child, 10s), 0) << read_text(child.stderr_path);
  EXPECT_NE(read_text(child.stderr_path).find("interrupted"), std::string::npos);

  const LoadResult log = load_rcg_file(out);
  ASSERT_FALSE(log.error) << log.error->message;  // gzip trailer present
  expect_same_shows(*log.timeline, *decoded(*records, 150));
}

// Issue #13: a server stopped at cycle 97 and another match started on the same port.
// The peer plays game1 to cycle 97, goes silent, and comes back as a new server playing
// game4 to its time_over.
struct TwoMatches {
  std::vector<CaptureRecord> first, second;
  std::size_t second_through_time_over = 0;
};
std::optional<TwoMatches> two_matches() {
  const auto p1 = fixture_path("game1_monitor_v5.bin.gz");
  const auto second = game4();
  if (!p1 || !second) return std::nullopt;
  TwoMatches m;
  for (CaptureRecord& r : load_capture(*p1).records) {
    const auto facts = show_facts(r.bytes);
    if (facts && facts->cycle > 97) break;
    m.first.push_back(std::move(r));
  }
  m.second = *second;
  for (std::size_t i = 0; i < m.second.size() && m.second_through_time_over == 0; ++i)
    if (m.second[i].bytes.starts_with("(show 200 (pm 2)")) m.second_through_time_over = i + 1;
  return m;
}

// Plays the first match, then (once the recorder has all of it) the second as a new server.
void play_two_matches(LoopbackServer& server, const TwoMatches& m) {
  ASSERT_TRUE(server.wait_for_sent(m.first.size(), 20s));
  server.restart_with(m.second);
}

TEST_F(RecordCommand, SplitsEachNewGameIntoItsOwnLog) {
  const auto m = two_matches();
  if (!m) GTEST_SKIP() << "fixtures game1_monitor_v5 / game4_nocoach_commands_monitor_v5 not found";
  LoopbackServer server(m->first);
  ASSERT_TRUE(server.start());
  const std::string out = path("match.rcg.gz");
  const Child child = spawn_fieldlens({"record", "--connect", "127.0.0.1:" + std::to_string(server.init_endpoint().port),
                                       "--out", out, "--silence", "0.2"},
                                      path("stderr.txt"));
  ASSERT_GT(child.pid, 0);
  play_two_matches(server, *m);
  EXPECT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  const std::string said = read_text(child.stderr_path);

  const LoadResult first = load_rcg_file(out);
  ASSERT_FALSE(first.error) << first.error->message;
  const auto want_first = decoded(m->first, m->first.size());
  expect_same_shows(*first.timeline, *want_first);
  EXPECT_TRUE(first.timeline->params() == want_first->params());
  const std::string second_path = path("match-2.rcg.gz");
  const LoadResult second = load_rcg_file(second_path);
  ASSERT_FALSE(second.error) << second.error->message;
  EXPECT_TRUE(second.gzip);
  const auto want_second = decoded(m->second, m->second_through_time_over);
  expect_same_shows(*second.timeline, *want_second);
  EXPECT_TRUE(second.timeline->params() == want_second->params());
  EXPECT_FALSE(std::filesystem::exists(path("match-3.rcg.gz")));

  // Each file has its own summary line; the recording ended at game 2's time_over.
  EXPECT_NE(said.find("game 1: wrote " + std::to_string(want_first->size()) +
                      " shows (cycles 0..97, HeliosNorth vs HeliosSouth) to " + out),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("recording it to " + second_path), std::string::npos) << said;
  EXPECT_NE(said.find("time_over: game 2: wrote " + std::to_string(want_second->size()) +
                      " shows (cycles 0..200, NoCoachL vs NoCoachR) to " + second_path),
            std::string::npos)
      << said;
}

TEST_F(RecordCommand, SplitNeverStopsAtTheNewGame) {
  const auto m = two_matches();
  if (!m) GTEST_SKIP() << "fixtures game1_monitor_v5 / game4_nocoach_commands_monitor_v5 not found";
  LoopbackServer server(m->first);
  ASSERT_TRUE(server.start());
  const std::string out = path("match.rcg");
  const Child child = spawn_fieldlens({"record", "--connect", "127.0.0.1:" + std::to_string(server.init_endpoint().port),
                                       "--out", out, "--silence", "0.2", "--split", "never"},
                                      path("stderr.txt"));
  ASSERT_GT(child.pid, 0);
  play_two_matches(server, *m);
  EXPECT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  const std::string said = read_text(child.stderr_path);
  EXPECT_NE(said.find("a new game started after cycle 97: the server answered a new handshake"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("stopping (--split never)"), std::string::npos) << said;
  const LoadResult log = load_rcg_file(out);
  ASSERT_FALSE(log.error) << log.error->message;
  expect_same_shows(*log.timeline, *decoded(m->first, m->first.size()));
  EXPECT_FALSE(std::filesystem::exists(path("match-2.rcg")));
}

TEST_F(RecordCommand, ABadSplitIsAUsageError) {
  const Child child = spawn_fieldlens({"record", "--out", path("x.rcg"), "--split", "sometimes"}, path("stderr.txt"));
  EXPECT_EQ(wait_exit(child, 10s), 2);
  EXPECT_NE(read_text(child.stderr_path).find("--split"), std::string::npos) << read_text(child.stderr_path);
}

TEST_F(RecordCommand, BadHostPortIsAUsageError) {
  for (const std::string bad : {"127.0.0.1:70000", "127.0.0.1:", "127.0.0.1:abc", ":6000"}) {
    const Child child = spawn_fieldlens({"record", "--connect", bad, "--out", path("x.rcg")},
                                        path("stderr.txt"));
    EXPECT_EQ(wait_exit(child, 10s), 2) << bad;
    EXPECT_NE(read_text(child.stderr_path).find("--connect"), std::string::npos) << bad;
  }
  const Child no_out = spawn_fieldlens({"record", "--connect", "127.0.0.1"}, path("stderr.txt"));
  EXPECT_EQ(wait_exit(no_out, 10s), 2);
}

TEST_F(RecordCommand, NoServerWaitsThenGivesUpAfterTimeout) {
  // A bound socket that never answers stands in for a host with no server.
  auto silent = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(silent);
  const std::string where = "127.0.0.1:" + std::to_string(silent->local_endpoint().port);
  const Child child = spawn_fieldlens({"record", "--connect", where, "--out", path("none.rcg"),
                                       "--timeout", "0.5"},
                                      path("stderr.txt"));
  EXPECT_EQ(wait_exit(child, 20s), 1);
  const std::string said = read_text(child.stderr_path);
  EXPECT_NE(said.find("waiting for server at " + where), std::string::npos) << said;
  EXPECT_NE(said.find("no server answered"), std::string::npos) << said;
}

// `record --debug-out`: the agents' datagrams sent to the debug port while the game is recorded
// are saved in the capture form, each one byte for byte. The peer holds the game until they are
// sent; what is queued on the port when the recording stops is still saved.
TEST_F(RecordCommand, DebugOutSavesTheAgentsDatagramsAsACapture) {
  auto records = game4();
  const auto debug_path = fixture_path("game5_debug/game5_debugserver.bin.gz");
  if (!records || !debug_path) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 or game5_debug absent";
  CaptureLoad debug_capture = load_capture(*debug_path);
  ASSERT_GT(debug_capture.records.size(), 100u);
  const std::vector<CaptureRecord> sent(debug_capture.records.begin(), debug_capture.records.begin() + 100);
  std::uint16_t port = 0;
  {
    auto probe = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});  // a free port, given back at once
    ASSERT_TRUE(probe);
    port = probe->local_endpoint().port;
  }
  LoopbackServer server(*records);
  server.pause_at(20);
  ASSERT_TRUE(server.start());
  const std::string out = path("game4.rcg"), debug_out = path("agents.bin.gz");
  const Child child = spawn_fieldlens({"record", "--connect", "127.0.0.1:" + std::to_string(server.init_endpoint().port),
                                       "--out", out, "--debug-out", debug_out, "--debug-port", std::to_string(port)},
                                      path("stderr.txt"));
  ASSERT_GT(child.pid, 0);
  // The debug port opens before the monitor connects: once shows go out, it listens.
  ASSERT_TRUE(server.wait_for_sent(20, 20s)) << read_text(child.stderr_path);
  auto agent = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(agent);
  for (const CaptureRecord& r : sent) ASSERT_TRUE(agent->send_to(UdpEndpoint{kLoopbackIp, port}, r.bytes));
  server.resume();
  EXPECT_EQ(wait_exit(child, 30s), 0) << read_text(child.stderr_path);
  const std::string said = read_text(child.stderr_path);
  EXPECT_NE(said.find("debug: saved 100 datagrams"), std::string::npos) << said;
  const CaptureLoad saved = load_capture(debug_out);
  ASSERT_FALSE(saved.error) << *saved.error;
  ASSERT_EQ(saved.records.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) EXPECT_EQ(saved.records[i].bytes, sent[i].bytes) << i;
}

TEST_F(RecordCommand, AnUnwritableDebugOutIsAnErrorNamingTheOption) {
  auto silent = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(silent);
  const Child child = spawn_fieldlens({"record", "--connect", "127.0.0.1:" + std::to_string(silent->local_endpoint().port),
                                       "--out", path("x.rcg"), "--debug-out", path("no/such/dir/a.bin"),
                                       "--timeout", "0.5"},
                                      path("stderr.txt"));
  EXPECT_EQ(wait_exit(child, 20s), 1);
  EXPECT_NE(read_text(child.stderr_path).find("--debug-out"), std::string::npos) << read_text(child.stderr_path);
}

}  // namespace
}  // namespace monitor
