#pragma once
// Whole-buffer gzip inflate with libdeflate, 2-3x faster than zlib's streaming inflate: a
// .gz held in memory (one or more complete members) becomes its text in one pass, which the
// reader then parses in parallel. Only for data that inflates cleanly: on bad, truncated or
// trailing bytes it gives up, and the reader streams the input through zlib instead, which
// keeps the valid prefix and says where the fault is.
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>

namespace monitor {

struct InflatedText {
  struct Free {
    void operator()(char* p) const;
  };
  std::unique_ptr<char[], Free> bytes;  // not zero-filled first: inflate writes every byte used
  std::size_t size = 0;
  std::string_view view() const { return {bytes.get(), size}; }
};

// Every gzip member of `packed`, in order, or nullopt when `packed` is not a sequence of
// complete, valid members (or the text would not fit in memory).
std::optional<InflatedText> inflate_gzip_whole(std::string_view packed);

}  // namespace monitor
