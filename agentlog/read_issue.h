#pragma once
// What went wrong reading untrusted agent files: where (file, line, byte offset) and what. A
// reader keeps going after an issue; the list keeps the first kMaxKept and counts the rest, so a
// file of binary noise cannot grow it without bound.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace agentlog {

struct ReadIssue {
  std::string file;
  std::uint64_t line = 0;    // 1-based; 0 when not about one line
  std::uint64_t offset = 0;  // byte offset in the (unpacked) file
  std::string what;
};

// "FILE:LINE (byte OFFSET): WHAT"
std::string describe(const ReadIssue& issue);

class IssueList {
 public:
  static constexpr std::size_t kMaxKept = 100;
  void add(ReadIssue issue);
  const std::vector<ReadIssue>& kept() const { return kept_; }
  std::uint64_t total() const { return total_; }
  bool empty() const { return total_ == 0; }

 private:
  std::vector<ReadIssue> kept_;
  std::uint64_t total_ = 0;
};

}  // namespace agentlog
