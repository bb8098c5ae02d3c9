#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/gui/game_session.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::gui {
namespace {

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("fieldlens-" + std::to_string(::getpid()) + "-" + name);
}

TEST(GameSession, RecordingWritesTheShownTimelineAsALogThatReadsBack) {
  GameSession session;
  session.open_sample();
  ASSERT_GT(session.source().size(), 200u);
  const auto path = temp("record.rcg.gz");
  std::string error;
  ASSERT_TRUE(session.start_recording(path.string(), error)) << error;
  EXPECT_TRUE(session.recording());
  session.sync_recording();
  session.stop_recording();
  EXPECT_FALSE(session.recording());
  const monitor::LoadResult back = monitor::load_rcg_file(path.string());
  EXPECT_FALSE(back.error) << back.error->message;
  EXPECT_EQ(back.timeline->size(), session.source().size());
  EXPECT_EQ(back.timeline->world(100), session.source().world(100));
  std::filesystem::remove(path);
}

TEST(GameSession, ABadRecordingPathOrLogIsAnErrorNotACrash) {
  GameSession session;
  session.open_sample();
  std::string error;
  EXPECT_FALSE(session.start_recording("/nonexistent-dir/x.rcg", error));
  EXPECT_NE(error.find("/nonexistent-dir/x.rcg"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(session.open_log("/nonexistent-dir/game.rcg", error));
  EXPECT_NE(error.find("/nonexistent-dir/game.rcg"), std::string::npos) << error;
  EXPECT_GT(session.source().size(), 0u);  // still the sample
}

TEST(GameSession, AnEmptyFileOrADirectoryIsRefusedBeforeAnyThreadStarts) {
  GameSession session;
  session.open_sample();
  const auto empty = temp("empty.rcg");
  { std::ofstream touch(empty); }
  std::string error;
  EXPECT_FALSE(session.open_log(empty.string(), error));
  EXPECT_NE(error.find("is empty"), std::string::npos) << error;
  error.clear();
  const auto dir = temp("dir.rcg");
  std::filesystem::create_directory(dir);
  EXPECT_FALSE(session.open_log(dir.string(), error));
  EXPECT_NE(error.find(dir.string()), std::string::npos) << error;
  EXPECT_FALSE(session.loading());
  EXPECT_GT(session.source().size(), 0u);  // still the sample
  std::filesystem::remove(empty);
  std::filesystem::remove(dir);
}

TEST(GameSession, ALogLoadsInTheBackground) {
  const auto path = std::filesystem::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "fixture absent: " << path;
  GameSession session;
  std::string error;
  ASSERT_TRUE(session.open_log(path.string(), error)) << error;
  while (session.loading()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_FALSE(session.take_error());
  EXPECT_EQ(session.source().size(), monitor::load_rcg_file(path.string()).timeline->size());
}

}  // namespace
}  // namespace fieldlens::gui
