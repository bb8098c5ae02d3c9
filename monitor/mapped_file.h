#pragma once
// A regular file mapped read-only, its pages asked for ahead (the kernel maps the page
// cache in large steps): no copy of the text and no fresh pages to zero, so a 30 MB log is
// in reach in a few ms instead of the ~40 ms a read() into a new buffer takes.
// A file truncated by someone else while mapped would fault (SIGBUS): only for one-shot
// reads such as `fieldlens info`.
#include <optional>
#include <string>
#include <string_view>

namespace monitor {

class MappedFile {
 public:
  // nullopt when `path` is not a non-empty regular file that can be mapped (then read it).
  static std::optional<MappedFile> open(const std::string& path);
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&&) = delete;
  MappedFile(const MappedFile&) = delete;
  ~MappedFile();
  std::string_view bytes() const { return {data_, size_}; }

 private:
  MappedFile(const char* data, std::size_t size) : data_(data), size_(size) {}
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace monitor
