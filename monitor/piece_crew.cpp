#include "monitor/piece_crew.h"

#include <algorithm>

namespace monitor {
namespace {

// A waiter spins this long (about 0.1 ms) before sleeping: the other side usually answers
// sooner, and a sleeping thread takes far longer to wake on a busy VM.
constexpr int kSpins = 4000;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Waits until `value` is no longer `old`; returns the new value.
std::uint32_t wait_change(const std::atomic<std::uint32_t>& value, std::uint32_t old) {
  std::uint32_t now = value.load();
  for (int spin = 0; now == old && spin < kSpins; ++spin) {
    cpu_relax();
    now = value.load();
  }
  while (now == old) {
    value.wait(old);
    now = value.load();
  }
  return now;
}

}  // namespace

std::vector<std::string_view> cut_into_pieces(std::string_view block, unsigned threads) {
  constexpr std::size_t kMaxPieces = 1 << 20;  // the claims word has 24 bits for a piece index
  const std::size_t count =
      std::min(kMaxPieces, std::max<std::size_t>(2 * std::size_t{threads}, block.size() / kPieceBytes));
  std::vector<std::string_view> pieces;
  std::size_t at = 0;
  for (std::size_t k = 1; k <= count && at < block.size(); ++k) {
    std::size_t end = block.size();
    if (k < count) {
      const std::size_t nl = block.find('\n', std::max(at, block.size() * k / count));
      end = nl == std::string_view::npos ? block.size() : nl + 1;
    }
    pieces.push_back(block.substr(at, end - at));
    at = end;
  }
  return pieces;
}

PieceCrew::PieceCrew(unsigned helpers) {
  for (unsigned k = 0; k < helpers; ++k) decoders_.push_back(std::make_unique<LogBlockDecoder>());
  for (unsigned k = 0; k < helpers; ++k) threads_.emplace_back([this, k] { helper_loop(*decoders_[k]); });
}

PieceCrew::~PieceCrew() {
  if (!pieces_.empty()) wait_for_helpers();  // a block still shared: its text may go next
  stop_.store(true);
  job_.fetch_add(1);
  job_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void PieceCrew::start(std::vector<std::string_view> pieces) {
  pieces_ = std::move(pieces);
  decoded_.assign(pieces_.size(), Decoded{});
  done_.store(0);
  gen_ = (gen_ + 1) & 0xFFFF;
  claims_.store(pack(gen_, 0, pieces_.size()));
  job_.fetch_add(1);
  job_.notify_all();
}

bool PieceCrew::take_front(std::size_t& index) {
  std::uint64_t w = claims_.load();
  while (front_of(w) < back_of(w)) {
    if (claims_.compare_exchange_weak(w, pack(gen_, front_of(w) + 1, back_of(w)))) {
      index = front_of(w);
      return true;
    }
  }
  return false;
}

std::size_t PieceCrew::wait_for_helpers() {
  std::uint64_t w = claims_.load();
  while (front_of(w) < back_of(w) && !claims_.compare_exchange_weak(w, pack(gen_, back_of(w), back_of(w)))) {
  }
  const std::size_t first_helper = back_of(w);
  const auto expected = static_cast<std::uint32_t>(pieces_.size() - first_helper);
  for (std::uint32_t now = done_.load(); now != expected;) now = wait_change(done_, now);
  return first_helper;
}

void PieceCrew::helper_loop(LogBlockDecoder& decoder) {
  std::uint32_t seen = 0;
  std::uint64_t cleared_gen = 0;  // the block whose pieces the decoder holds
  while (true) {
    seen = wait_change(job_, seen);
    if (stop_.load()) return;
    std::uint64_t w = claims_.load();
    const std::uint64_t gen = gen_of(w);
    if (gen != cleared_gen) {
      decoder.clear();
      cleared_gen = gen;
    }
    while (gen_of(w) == gen && front_of(w) < back_of(w)) {
      if (!claims_.compare_exchange_weak(w, pack(gen, front_of(w), back_of(w) - 1))) continue;
      const std::size_t index = back_of(w) - 1;
      decoded_[index] = Decoded{&decoder, decoder.decode_more(pieces_[index])};
      done_.fetch_add(1);
      // The loading thread sleeps only once the ends met.
      w = claims_.load();
      if (front_of(w) >= back_of(w) || gen_of(w) != gen) done_.notify_all();
    }
  }
}

}  // namespace monitor
