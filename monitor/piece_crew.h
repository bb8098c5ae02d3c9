#pragma once
// The threads of a parallel log load. A block of whole lines is cut into pieces; the
// loading thread takes pieces from the front and parses them straight into the timeline,
// while helper threads take pieces from the back, each decoding into its own
// LogBlockDecoder, until the two ends meet. The loading thread then appends the helpers'
// pieces in order. Where the ends meet is decided at run time, so a helper that starts
// late (or runs on a busy core) only shifts the meeting point instead of stalling the load.
// The helpers live as long as the crew (one load), waiting between blocks.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <thread>
#include <vector>

#include "monitor/log_block_decoder.h"

namespace monitor {

// Pieces shared between threads: small enough that the wait where the two ends meet is
// short (about one piece's decode time, ~0.4 ms), large enough that taking one costs nothing.
inline constexpr std::size_t kPieceBytes = 256 << 10;

// `block` (whole lines, each ending in '\n') cut at line starts into about
// max(2 * threads, size / kPieceBytes) pieces; fewer where lines are longer than a piece.
std::vector<std::string_view> cut_into_pieces(std::string_view block, unsigned threads);

class PieceCrew {
 public:
  explicit PieceCrew(unsigned helpers);
  ~PieceCrew();
  PieceCrew(const PieceCrew&) = delete;
  PieceCrew& operator=(const PieceCrew&) = delete;

  // ---- the loading thread ----
  // Shares out `pieces` (each whole lines); they must stay valid until wait_for_helpers().
  void start(std::vector<std::string_view> pieces);
  // The next piece from the front; false once the helpers hold all the rest.
  bool take_front(std::size_t& index);
  // Ends the sharing: takes whatever is left, waits until the helpers finished theirs,
  // and returns the first helper piece (pieces from there to the end are decoded).
  std::size_t wait_for_helpers();

  struct Decoded {
    LogBlockDecoder* decoder = nullptr;
    LogBlockDecoder::Range lines;
  };
  // A helper's piece, valid after wait_for_helpers() until the next start().
  const Decoded& decoded(std::size_t index) const { return decoded_[index]; }
  const std::vector<std::string_view>& pieces() const { return pieces_; }

 private:
  // The claims in one word: generation (16 bits) | front (24) | back (24).
  static std::uint64_t pack(std::uint64_t gen, std::uint64_t front, std::uint64_t back) {
    return gen << 48 | front << 24 | back;
  }
  static std::uint64_t gen_of(std::uint64_t w) { return w >> 48; }
  static std::uint64_t front_of(std::uint64_t w) { return (w >> 24) & 0xFFFFFF; }
  static std::uint64_t back_of(std::uint64_t w) { return w & 0xFFFFFF; }

  void helper_loop(LogBlockDecoder& decoder);

  std::vector<std::string_view> pieces_;
  std::vector<Decoded> decoded_;
  std::atomic<std::uint64_t> claims_{0};
  std::atomic<std::uint32_t> job_{0};   // bumped for each block (and to stop)
  std::atomic<std::uint32_t> done_{0};  // helper pieces finished in this block
  std::atomic<bool> stop_{false};
  std::uint64_t gen_ = 0;
  std::vector<std::unique_ptr<LogBlockDecoder>> decoders_;
  std::vector<std::thread> threads_;
};

}  // namespace monitor
