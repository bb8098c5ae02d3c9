#pragma once
// A debug-server log (TEAM-UNUM.dcl): `%% step C` / `%% debug [MESSAGE]` records. Indexed on
// open by the message's (time C,S); a record is parsed (debug_message.h) only when asked.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "agentlog/debug_message.h"
#include "agentlog/read_issue.h"
#include "agentlog/source_bytes.h"

namespace agentlog {

struct DclRecord {
  LogTime time;
  std::uint64_t offset = 0;  // the message's first byte (after "%% debug [")
  std::uint32_t length = 0;  // up to the line's last ']'
  std::uint64_t line = 0;    // 1-based
};

struct DclCounts {
  std::uint64_t lines = 0;
  std::uint64_t step_lines = 0;   // "%% step N"
  std::uint64_t debug_lines = 0;  // "%% debug [...]"
  std::uint64_t other_lines = 0;  // anything else: skipped with an issue
  std::uint64_t repeated = 0;     // debug records whose time is not after the previous: not indexed
};

class DclFile {
 public:
  static DclFile open(const std::string& path);
  static DclFile from_bytes(std::string name, SourceBytes bytes);

  const std::string& name() const { return name_; }
  const std::vector<DclRecord>& records() const { return records_; }
  const DclCounts& counts() const { return counts_; }
  const IssueList& issues() const { return issues_; }

  std::span<const DclRecord> cycle_records(int cycle) const;
  std::string_view text(const DclRecord& record) const;
  // The record parsed, as written (the agent's frame).
  DebugView decode(const DclRecord& record) const;

 private:
  void index();
  std::string name_;
  SourceBytes bytes_;
  std::vector<DclRecord> records_;
  DclCounts counts_;
  IssueList issues_;
};

}  // namespace agentlog
