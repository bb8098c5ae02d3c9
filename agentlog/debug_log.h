#pragma once
// A librcsc debug log (TEAM-UNUM.log), indexed on open: one entry per run of lines with the same
// (cycle, stopped), in file order (cycles never go back; the stopped count may), with the byte
// range of its lines and the OR of their levels. A cycle's messages and shapes are decoded
// only when asked. Memory: the mapped (or, for .gz, inflated) bytes plus ~48 bytes an entry.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "agentlog/levels.h"
#include "agentlog/log_line.h"
#include "agentlog/read_issue.h"
#include "agentlog/source_bytes.h"

namespace agentlog {

struct CycleEntry {
  LogTime time;
  std::uint64_t offset = 0;  // first byte of its first line
  std::uint64_t end = 0;     // one past its last line's '\n'
  std::uint64_t first_line = 0;  // 1-based line number of its first line
  std::uint32_t lines = 0;
  LevelMask levels = 0;      // OR of its lines' levels ("next cycle with PASS")
};

// What the index saw, line by line (every line of the file is in exactly one counter).
struct LogCounts {
  std::uint64_t lines = 0;        // every line, the last one even without '\n'
  std::uint64_t indexed = 0;      // lines with a header inside an entry
  std::uint64_t stray = 0;        // no valid header: joined to the previous message on decode
  std::uint64_t out_of_order = 0; // a cycle before the previous one: not indexed until passed
  std::uint64_t by_type[128] = {};  // indexed lines by their type letter (ASCII)
};

struct CycleData {
  std::vector<Message> messages;
  std::vector<Shape> shapes;
  std::uint64_t stray_joined = 0;  // header-less lines added to the message before them
  IssueList issues;                // bad shapes, unknown types, stray text with nothing before it
};

class DebugLog {
 public:
  // Opens and indexes; a file that cannot be read gives an empty index and an issue.
  static DebugLog open(const std::string& path);
  static DebugLog from_bytes(std::string name, SourceBytes bytes);

  const std::string& name() const { return name_; }
  const std::vector<CycleEntry>& entries() const { return entries_; }
  const LogCounts& counts() const { return counts_; }
  const IssueList& issues() const { return issues_; }
  std::string_view bytes() const { return bytes_.view(); }
  const SourceBytes& source() const { return bytes_; }

  // The entries of one cycle (every stopped step), in order.
  std::span<const CycleEntry> cycle_entries(int cycle) const;
  // The entry of (cycle, stopped): the last one with that time (a cycle's stopped count
  // restarts at kick-off, and the later run is the one the shows follow); null if none.
  const CycleEntry* entry_for(LogTime time) const;
  // The entry holding byte `offset`, or entries().size().
  std::size_t entry_at(std::uint64_t offset) const;
  // Lines of one entry / of every stopped step of a cycle whose level & `levels` != 0.
  CycleData decode(const CycleEntry& entry, LevelMask levels = kAllLevels) const;
  CycleData decode_cycle(int cycle, LevelMask levels = kAllLevels) const;

  static constexpr std::uint32_t kMaxDecodedLines = 65536;  // a cycle, as soccerwindow2

 private:
  void index();
  void decode_into(const CycleEntry& entry, LevelMask levels, CycleData& out) const;
  std::string name_;
  SourceBytes bytes_;
  std::vector<CycleEntry> entries_;
  LogCounts counts_;
  IssueList issues_;
};

}  // namespace agentlog
