// The piece sharing of a parallel load: every piece of a block is read exactly once, by the
// loading thread from the front or by a helper from the back, block after block, whatever
// the helpers' timing; and the cut lands on line starts.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "monitor/piece_crew.h"

namespace monitor {
namespace {

// Plain text lines (not log lines: the decoder keeps them as text).
std::string numbered_lines(int count, int width) {
  std::string text;
  for (int i = 0; i < count; ++i)
    text += "line " + std::to_string(i) + " " + std::string(i % width, 'x') + "\n";
  return text;
}

TEST(CutIntoPieces, CoversTheBlockInOrderAndCutsOnlyAfterANewline) {
  const std::string text = numbered_lines(50000, 60);  // ~2.9 MB: about 11 pieces
  for (unsigned threads : {2u, 3u, 8u}) {
    const std::vector<std::string_view> pieces = cut_into_pieces(text, threads);
    EXPECT_GE(pieces.size(), std::max<std::size_t>(2 * threads, text.size() / kPieceBytes));
    const char* at = text.data();
    for (std::string_view piece : pieces) {
      ASSERT_EQ(piece.data(), at);
      ASSERT_FALSE(piece.empty());
      ASSERT_EQ(piece.back(), '\n');
      at += piece.size();
    }
    EXPECT_EQ(at, text.data() + text.size());
  }
}

TEST(CutIntoPieces, ALineLongerThanAPieceStaysWhole) {
  const std::string text = "short\n" + std::string(3 * kPieceBytes, 'y') + "\nend\n";
  const std::vector<std::string_view> pieces = cut_into_pieces(text, 4);
  std::string joined;
  for (std::string_view piece : pieces) {
    ASSERT_FALSE(piece.empty());
    ASSERT_EQ(piece.back(), '\n');
    joined += piece;
  }
  EXPECT_EQ(joined, text);
  EXPECT_LT(pieces.size(), 8u);  // no piece could start inside the long line
}

// A helper's piece as the lines its decoder recorded.
std::string decoded_text(const PieceCrew& crew, std::size_t k) {
  const PieceCrew::Decoded& d = crew.decoded(k);
  if (d.decoder == nullptr) return "(not decoded)";
  std::string text;
  for (std::size_t l = d.lines.first; l < d.lines.end; ++l) {
    const LogBlockDecoder::Line& line = d.decoder->lines()[l];
    if (line.show != -1) return "(a show?)";
    text += crew.pieces()[k].substr(line.begin, line.length);
    text += '\n';
  }
  return text;
}

// One block through the crew: the loading thread's pieces and the helpers' decoded ones
// together give back every line of the block exactly once, in order.
void expect_every_line_once(PieceCrew& crew, const std::string& text, unsigned threads, bool loader_waits) {
  crew.start(cut_into_pieces(text, threads));
  std::string seen;
  std::size_t index = 0, expected_next = 0;
  while (crew.take_front(index)) {
    ASSERT_EQ(index, expected_next++);
    seen += crew.pieces()[index];
    // A slow loading thread: the helpers take most of the block.
    if (loader_waits) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const std::size_t first_helper = crew.wait_for_helpers();
  ASSERT_EQ(first_helper, expected_next);
  for (std::size_t k = first_helper; k < crew.pieces().size(); ++k) seen += decoded_text(crew, k);
  EXPECT_EQ(seen, text);
}

TEST(PieceCrew, EveryLineIsReadOnceBlockAfterBlock) {
  const std::string text = numbered_lines(20000, 40);  // ~0.9 MB
  for (unsigned threads : {2u, 4u}) {
    SCOPED_TRACE(threads);
    PieceCrew crew(threads - 1);
    for (int block = 0; block < 30; ++block) expect_every_line_once(crew, text, threads, block % 3 == 0);
  }
}

TEST(PieceCrew, TheLoadingThreadMayTakeEverythingOrNothing) {
  const std::string text = numbered_lines(20000, 40);
  PieceCrew crew(2);
  // Nothing taken from the front: the helpers' pieces cover the rest once they are done.
  crew.start(cut_into_pieces(text, 3));
  const std::size_t first_helper = crew.wait_for_helpers();
  for (std::size_t k = first_helper; k < crew.pieces().size(); ++k)
    EXPECT_EQ(decoded_text(crew, k), crew.pieces()[k]) << "piece " << k;
  // Then a block taken at once from the front, before the helpers woke up for it.
  crew.start(cut_into_pieces(text, 3));
  std::size_t index = 0;
  while (crew.take_front(index)) {
  }
  EXPECT_LE(crew.wait_for_helpers(), crew.pieces().size());
  // And a block left shared when the crew ends: the destructor waits for the helpers.
  crew.start(cut_into_pieces(text, 3));
}

}  // namespace
}  // namespace monitor
