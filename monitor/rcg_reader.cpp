#include "monitor/rcg_reader.h"

#include <zlib.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "monitor/gzip_whole.h"
#include "monitor/binary_log_reader.h"
#include "monitor/log_block_decoder.h"
#include "monitor/mapped_file.h"
#include "monitor/message_decoder.h"
#include "monitor/piece_crew.h"

namespace monitor {
namespace {

constexpr std::size_t kInflateChunk = 1 << 20;
// Below this a piece is not worth sharing.
constexpr std::size_t kMinPartBytes = 64 << 10;
// A load on one thread reports progress this often.
constexpr std::size_t kProgressStep = 1 << 20;

// Cuts the unpacked text into lines and applies each; stops at the first fault. With
// `cycles` (one thread only), a show line in the log's layout is counted there instead of
// decoded, and every show the timeline takes is counted there too.
class LineFeeder {
 public:
  LineFeeder(Timeline& timeline, LoadResult& result, unsigned threads, ShowCycles* cycles = nullptr)
      : timeline_(timeline), result_(result), threads_(cycles ? 1u : std::max(1u, threads)), cycles_(cycles) {}

  // Feeds more text; false once a fault was recorded.
  bool feed(std::string_view bytes) {
    if (failed()) return false;
    if (binary_ || (line_no_ == 0 && pending_.empty() && binary_log_version(bytes)))
      return feed_binary(bytes);
    if (!pending_.empty()) {
      const std::size_t nl = bytes.find('\n');
      if (nl == std::string_view::npos) {
        pending_.append(bytes);
        return true;
      }
      pending_.append(bytes.substr(0, nl));
      const std::string line = std::move(pending_);
      pending_.clear();
      if (!line_done(line, line.size() + 1)) return false;
      bytes.remove_prefix(nl + 1);
    }
    const std::size_t last_nl = bytes.rfind('\n');
    if (last_nl == std::string_view::npos) {
      pending_.assign(bytes);
      return true;
    }
    if (!whole_lines(bytes.substr(0, last_nl + 1))) return false;
    pending_.assign(bytes.substr(last_nl + 1));
    return true;
  }

  // Lines each ending in '\n', cut into pieces at line starts and shared with the helper
  // threads (piece_crew.h): this thread parses pieces from the front, the helpers decode
  // pieces from the back; then the helpers' pieces are appended in order.
  bool whole_lines(std::string_view block) {
    if (threads_ < 2 || block.size() < 2 * kMinPartBytes) {
      while (!block.empty()) {  // in steps, for the progress
        const std::size_t end =
            block.size() <= kProgressStep ? block.size() : block.find('\n', kProgressStep) + 1;
        if (!serial_lines(block.substr(0, end))) return false;
        block.remove_prefix(end);
        report_progress();
      }
      return true;
    }
    if (!crew_) crew_ = std::make_unique<PieceCrew>(threads_ - 1);
    crew_->start(cut_into_pieces(block, threads_));
    bool ok = true;
    for (std::size_t index = 0; ok && crew_->take_front(index);) {
      ok = serial_lines(crew_->pieces()[index]);
      report_progress();
    }
    const std::size_t first_helper = crew_->wait_for_helpers();
    for (std::size_t index = first_helper; ok && index < crew_->pieces().size(); ++index) {
      const PieceCrew::Decoded& d = crew_->decoded(index);
      ok = append_decoded(*d.decoder, d.lines, crew_->pieces()[index]);
      report_progress();
    }
    return ok;
  }

  // Called with the text bytes done as whole-text loads advance.
  void on_progress(std::function<void(std::uint64_t)> report) { report_ = std::move(report); }

  // The end of input: a last line without newline is still a line.
  bool finish() {
    if (failed()) return false;
    if (binary_) {
      if (!binary_->finish()) result_.error = binary_->error();
      if (cycles_) *cycles_ = show_cycles(timeline_);
      return !failed();
    }
    if (!pending_.empty()) {
      const std::string line = std::move(pending_);
      pending_.clear();
      if (!line_done(line, line.size())) return false;
    }
    if (line_no_ == 0) fail(0, "empty log");
    return !failed();
  }

  void fail(std::uint64_t offset, std::string message) {
    if (failed()) return;
    result_.error = LoadError{offset, line_no_, std::move(message)};
  }
  // A fault of the packed stream: it hits the line being assembled.
  void fail_stream(const std::string& what) {
    if (failed()) return;
    if (binary_) {
      result_.error = LoadError{offset_, 0, "byte " + std::to_string(offset_) + ": " + what};
      return;
    }
    result_.error = LoadError{offset_, line_no_ + 1,
                              "line " + std::to_string(line_no_ + 1) + " (byte " + std::to_string(offset_) +
                                  "): " + what};
  }
  bool failed() const { return result_.error.has_value(); }
  std::uint64_t offset() const { return offset_; }

 private:
  // Binary v3 logs are records, not lines: they go to their own reader.
  bool feed_binary(std::string_view bytes) {
    if (!binary_) binary_ = std::make_unique<BinaryLogReader>(timeline_);
    const bool ok = binary_->feed(bytes);
    result_.log_version = binary_->version();
    offset_ = binary_->offset();
    if (!ok) result_.error = binary_->error();
    return ok;
  }

  bool serial_lines(std::string_view block) {
    while (!block.empty()) {
      const std::size_t nl = static_cast<std::size_t>(
          static_cast<const char*>(std::memchr(block.data(), '\n', block.size())) - block.data());
      if (!line_done(block.substr(0, nl), nl + 1)) return false;
      block.remove_prefix(nl + 1);
    }
    return true;
  }

  void report_progress() {
    if (report_) report_(offset_);
  }

  // A piece decoded on a helper thread: packed shows go straight in, the rest as text.
  bool append_decoded(LogBlockDecoder& decoder, LogBlockDecoder::Range lines, std::string_view part) {
    const auto& shows = decoder.shows();
    for (std::size_t k = lines.first; k < lines.end; ++k) {
      const LogBlockDecoder::Line& line = decoder.lines()[k];
      if (line.show >= 0 && timeline_.append_packed(shows[static_cast<std::size_t>(line.show)],
                                                    decoder.dictionaries(), decoder.index_in_timeline(),
                                                    line.own_play_mode, line.own_teams)) {
        ++line_no_;
        offset_ += line.length + 1;
        continue;
      }
      if (!line_done(part.substr(line.begin, line.length), line.length + 1)) return false;
    }
    return true;
  }

  bool line_done(std::string_view line, std::size_t consumed) {
    ++line_no_;
    const std::uint64_t start = offset_;
    offset_ += consumed;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no_ == 1) return header(line, start);
    if (line.empty()) return true;
    const std::size_t shows_before = cycles_ ? timeline_.size() : 0;
    if (line.starts_with("(show ")) {
      if (cycles_) {
        if (const std::optional<int> cycle = log_show_cycle(line)) {
          cycles_->add(*cycle);
          return true;
        }
      }
      if (timeline_.append_show_line(line)) {
        count_new_show(shows_before);
        return true;
      }
    }
    const DecodeOutcome out = apply_datagram(line, timeline_);
    if (out.kind == DecodeOutcome::Error) {
      fail(start, "line " + std::to_string(line_no_) + " (byte " + std::to_string(start) +
                      "): " + out.detail);
      return false;
    }
    count_new_show(shows_before);
    return true;
  }

  void count_new_show(std::size_t shows_before) {
    if (cycles_ && timeline_.size() > shows_before) cycles_->add(timeline_.key(timeline_.size() - 1).cycle);
  }

  bool header(std::string_view line, std::uint64_t start) {
    if (line.size() >= 4 && line.substr(0, 3) == "ULG") {
      const char v = line[3];
      if (v == '4' || v == '5' || v == '6') {
        result_.log_version = v - '0';
        if (line.size() == 4) return true;
      } else if (v >= 1 && v <= 3) {
        fail(start, "binary game log (version " + std::to_string(int(v)) +
                        ") is not supported; only text logs ULG4/5/6");
        return false;
      }
    }
    fail(start, "line 1 (byte 0): not a text game log (expected ULG4, ULG5 or ULG6)");
    return false;
  }

  Timeline& timeline_;
  LoadResult& result_;
  unsigned threads_;
  ShowCycles* cycles_;
  std::unique_ptr<PieceCrew> crew_;  // the helper threads, started with the first big block
  std::function<void(std::uint64_t)> report_;
  std::unique_ptr<BinaryLogReader> binary_;  // set once the first bytes say binary (v1, ULG2, ULG3)
  std::string pending_;
  std::uint64_t offset_ = 0;
  std::uint64_t line_no_ = 0;
};

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Inflated text goes to a sink: buffer() is where to inflate, emit(n) hands on the n
// bytes written there (false: stop), fail() reports a fault of the packed stream.
// The parsing thread's own sink: each inflated piece is parsed at once.
class FeederSink {
 public:
  explicit FeederSink(LineFeeder& feeder) : feeder_(feeder) { out_.resize(kInflateChunk); }
  char* buffer(std::size_t& capacity) {
    capacity = out_.size();
    return out_.data();
  }
  bool emit(std::size_t n) { return feeder_.feed(std::string_view(out_.data(), n)); }
  void fail(const std::string& what) { feeder_.fail_stream(what); }

 private:
  LineFeeder& feeder_;
  std::string out_;
};

// Hands inflated text from an inflating thread to the parsing one through a few buffers
// in turn, so inflate and parse overlap (a .gz then loads in about the inflate time).
class TextRelay {
 public:
  TextRelay() {
    for (auto& s : slots_) s.resize(kInflateChunk);
  }
  // ---- inflating thread ----
  char* buffer(std::size_t& capacity) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return head_ - tail_ < kSlots || stopped_; });
    capacity = kInflateChunk;
    return slots_[head_ % kSlots].data();
  }
  bool emit(std::size_t n) {
    std::lock_guard lock(mutex_);
    if (stopped_) return false;
    sizes_[head_ % kSlots] = n;
    ++head_;
    changed_.notify_all();
    return true;
  }
  void fail(const std::string& what) {
    std::lock_guard lock(mutex_);
    error_ = what;
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  // ---- parsing thread ----
  // The next inflated text (valid until done()); false once the inflater closed.
  bool next(std::string_view& text) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return tail_ < head_ || closed_; });
    if (tail_ == head_) return false;
    text = std::string_view(slots_[tail_ % kSlots].data(), sizes_[tail_ % kSlots]);
    return true;
  }
  void done() {
    std::lock_guard lock(mutex_);
    ++tail_;
    changed_.notify_all();
  }
  void stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }
  const std::optional<std::string>& error() const { return error_; }  // after the inflater ended

 private:
  static constexpr std::size_t kSlots = 4;
  std::array<std::string, kSlots> slots_;
  std::array<std::size_t, kSlots> sizes_{};
  std::size_t head_ = 0, tail_ = 0;  // published / released
  bool closed_ = false, stopped_ = false;
  std::optional<std::string> error_;
  std::mutex mutex_;
  std::condition_variable changed_;
};

// Streams gzip (concatenated members too) into a sink.
class GzipSource {
 public:
  GzipSource() {
    std::memset(&zs_, 0, sizeof(zs_));
    ok_ = inflateInit2(&zs_, 15 + 16) == Z_OK;
  }
  ~GzipSource() { inflateEnd(&zs_); }
  bool ok() const { return ok_; }

  // Inflates `in` (one piece of the file); `last` when no more follows.
  template <class Sink>
  bool push(std::string_view in, bool last, Sink& sink, std::uint64_t& packed_done) {
    zs_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    zs_.avail_in = static_cast<uInt>(in.size());
    while (zs_.avail_in > 0 || (last && !ended_)) {
      if (ended_) {
        // Another gzip member follows (or trailing junk).
        if (!is_gzip(std::string_view(reinterpret_cast<const char*>(zs_.next_in), zs_.avail_in))) {
          if (zs_.avail_in == 1 && last) break;  // a lone byte is not a member
          sink.fail("junk after the gzip stream at packed byte " +
                    std::to_string(packed_done + (in.size() - zs_.avail_in)));
          return false;
        }
        inflateReset(&zs_);
        ended_ = false;
      }
      std::size_t capacity = 0;
      char* out = sink.buffer(capacity);
      zs_.next_out = reinterpret_cast<Bytef*>(out);
      zs_.avail_out = static_cast<uInt>(capacity);
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      const std::size_t produced = capacity - zs_.avail_out;
      if (produced > 0 && !sink.emit(produced)) return false;
      if (rc == Z_STREAM_END) {
        ended_ = true;
        continue;
      }
      if (rc == Z_BUF_ERROR || (rc == Z_OK && produced == 0 && zs_.avail_in == 0)) {
        if (last) {
          sink.fail("the gzip stream is truncated");
          return false;
        }
        break;  // needs more input
      }
      if (rc != Z_OK) {
        sink.fail(std::string("the gzip stream is corrupt (") + (zs_.msg ? zs_.msg : "zlib error") + ")");
        return false;
      }
    }
    packed_done += in.size();
    return true;
  }

 private:
  z_stream zs_;
  bool ok_ = false;
  bool ended_ = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Pieces of the stored input in order (gzip detected on the first one), fed on as they come.
class StreamLoader {
 public:
  StreamLoader(LoadResult& result, unsigned threads)
      : result_(result), feeder_(*result.timeline, result, threads), overlap_(threads > 1) {}

  // False once loading stopped (fault); `last` marks the final piece.
  bool push(std::string_view piece, bool last) {
    if (first_) {
      first_ = false;
      result_.gzip = is_gzip(piece);
      if (result_.gzip) {
        gz_ = std::make_unique<GzipSource>();
        if (!gz_->ok()) {
          feeder_.fail(0, "zlib could not start");
          return false;
        }
      }
    }
    bool ok = !gz_ ? feeder_.feed(piece) : overlap_ ? inflate_beside(piece, last) : inflate_here(piece, last);
    if (ok && last) ok = feeder_.finish();
    result_.text_bytes = feeder_.offset();
    return ok;
  }

 private:
  bool inflate_here(std::string_view piece, bool last) {
    FeederSink sink(feeder_);
    return gz_->push(piece, last, sink, packed_done_);
  }
  // The piece inflated on a second thread while this one parses what it has inflated.
  bool inflate_beside(std::string_view piece, bool last) {
    TextRelay relay;
    std::thread inflater([&] {
      gz_->push(piece, last, relay, packed_done_);
      relay.close();
    });
    bool ok = true;
    std::string_view text;
    while (relay.next(text)) {
      ok = feeder_.feed(text);
      relay.done();
      if (!ok) {
        relay.stop();
        break;
      }
    }
    inflater.join();
    if (ok && relay.error()) {
      feeder_.fail_stream(*relay.error());
      ok = false;
    }
    return ok;
  }

  LoadResult& result_;
  LineFeeder feeder_;
  bool overlap_;
  std::unique_ptr<GzipSource> gz_;
  std::uint64_t packed_done_ = 0;
  bool first_ = true;
};

constexpr std::size_t kReadStep = 4 << 20;

unsigned threads_to_use(unsigned asked) {
  if (asked > 0) return asked;
  return std::clamp(std::thread::hardware_concurrency(), 1u, kMaxLoadThreads);
}

// A whole-buffer inflate reports no progress while it runs: its share of the stored bytes
// is reported when it ends, the rest as the text is parsed (about their shares of the wall
// time on two cores: libdeflate ~32 ms CPU for game1, the parse ~120 ms CPU over two threads).
constexpr double kInflateShare = 0.35;

// Text that is all in memory (plain, or a .gz inflated whole) is fed in one go, so the
// threads share it out once; progress is reported as the loading thread advances, mapped
// from text bytes into `stored_total` with the first `stored_before` already done.
void parse_whole_text(std::string_view text, std::uint64_t stored_before, std::uint64_t stored_total,
                      LoadResult& result, unsigned threads, const Progress& progress, ShowCycles* cycles) {
  LineFeeder feeder(*result.timeline, result, threads, cycles);
  if (progress && !text.empty())
    feeder.on_progress([&](std::uint64_t done) {
      const double share = static_cast<double>(std::min<std::uint64_t>(done, text.size())) / text.size();
      progress(stored_before + static_cast<std::uint64_t>(share * (stored_total - stored_before)), stored_total);
    });
  if (feeder.feed(text)) feeder.finish();
  if (progress) progress(stored_total, stored_total);
  result.text_bytes = feeder.offset();
}

// load_rcg_bytes_into, and with `cycles` scan_rcg_file's reading.
LoadResult load_bytes(std::string_view bytes, std::shared_ptr<Timeline> timeline, const Progress& progress,
                      unsigned threads, ShowCycles* cycles) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadResult result;
  result.timeline = timeline ? std::move(timeline) : std::make_shared<Timeline>();
  if (is_gzip(bytes)) {
    // Nothing is appended before the inflate succeeds, so a fault can still go the streaming way.
    if (const std::optional<InflatedText> text = inflate_gzip_whole(bytes)) {
      const auto inflated = static_cast<std::uint64_t>(kInflateShare * static_cast<double>(bytes.size()));
      if (progress) progress(inflated, bytes.size());
      parse_whole_text(text->view(), inflated, bytes.size(), result, threads_to_use(threads), progress, cycles);
      result.gzip = true;
      result.seconds = seconds_since(t0);
      return result;
    }
  } else {
    parse_whole_text(bytes, 0, bytes.size(), result, threads_to_use(threads), progress, cycles);
    result.seconds = seconds_since(t0);
    return result;
  }
  StreamLoader loader(result, threads_to_use(threads));
  const std::uint64_t total = bytes.size();
  std::size_t at = 0;
  do {
    const std::string_view piece = bytes.substr(at, kReadStep);
    at += piece.size();
    const bool ok = loader.push(piece, at >= bytes.size());
    if (progress) progress(at, total);
    if (!ok) break;
  } while (at < bytes.size());
  if (cycles) *cycles = show_cycles(*result.timeline);  // the fault path decodes every show
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace

LoadResult load_rcg_bytes_into(std::string_view bytes, std::shared_ptr<Timeline> timeline,
                               const Progress& progress, unsigned threads) {
  return load_bytes(bytes, std::move(timeline), progress, threads, nullptr);
}

LoadResult load_rcg_bytes(std::string_view bytes, const Progress& progress, unsigned threads) {
  return load_rcg_bytes_into(bytes, nullptr, progress, threads);
}

// Read and parsed piece by piece: memory stays at a few MB beyond the timeline.
LoadResult load_rcg_file(const std::string& path, const Progress& progress, unsigned threads) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadResult result;
  result.timeline = std::make_shared<Timeline>();
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    result.error = LoadError{0, 0, "cannot open '" + path + "': " + std::strerror(errno)};
    return result;
  }
  std::uint64_t total = 0;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    total = size > 0 ? static_cast<std::uint64_t>(size) : 0;
  }
  std::fseek(f, 0, SEEK_SET);
  StreamLoader loader(result, threads_to_use(threads));
  std::string piece(kReadStep, '\0');
  std::uint64_t done = 0;
  bool first = true;
  while (true) {
    std::size_t n = std::fread(piece.data(), 1, piece.size(), f);
    if (first && is_gzip(std::string_view(piece.data(), n)) && !std::ferror(f)) {
      // A .gz is small beside its text: read it whole and inflate it in one go.
      piece.resize(n);
      piece.reserve(std::max<std::uint64_t>(total, n));
      char more[1 << 16];
      while ((n = std::fread(more, 1, sizeof(more), f)) > 0) piece.append(more, n);
      if (!std::ferror(f)) {
        std::fclose(f);
        LoadResult whole = load_rcg_bytes_into(piece, nullptr, progress, threads);
        whole.seconds = seconds_since(t0);
        return whole;
      }
      result.error = LoadError{0, 0, "read error in '" + path + "'"};
      break;
    }
    first = false;
    if (std::ferror(f)) {
      if (!result.error) result.error = LoadError{done, 0, "read error in '" + path + "'"};
      break;
    }
    done += n;
    const bool last = n < piece.size() || std::feof(f) != 0;
    const bool ok = loader.push(std::string_view(piece.data(), n), last);
    if (progress) progress(done, std::max(total, done));
    if (!ok || last) break;
  }
  std::fclose(f);
  result.seconds = seconds_since(t0);
  return result;
}

LoadResult scan_rcg_file(const std::string& path, ShowCycles& cycles, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  cycles = {};
  if (const std::optional<MappedFile> file = MappedFile::open(path)) {
    LoadResult result = load_bytes(file->bytes(), nullptr, progress, 1, &cycles);
    result.seconds = seconds_since(t0);
    return result;
  }
  LoadResult result = load_rcg_file(path, progress);  // a pipe, an empty or unreadable file
  cycles = show_cycles(*result.timeline);
  return result;
}

}  // namespace monitor
