#pragma once
// The agents' debug-server messages read from their .dcl files (the file-backed
// DebugViewSource; a live debug port is the other one). Each view is parsed from its record
// only when asked, and turned to the server's frame.
#include <array>
#include <memory>

#include "agentlog/dcl_file.h"
#include "agentlog/debug_view_source.h"

namespace agentlog {

class DclViewSource final : public DebugViewSource {
 public:
  // The file of player (side, unum), 1..11 or kCoachNumber; a second one replaces the first.
  void add(model::Side side, int unum, std::shared_ptr<const DclFile> dcl);
  // The .dcl of a player, if one was added.
  const DclFile* file(model::Side side, int unum) const;
  bool empty() const;

  std::optional<DebugView> view(model::Side side, int unum, int cycle) const override;

 private:
  static constexpr int kSlots = 12;  // unum 1..12 (12: the coach)
  std::array<std::shared_ptr<const DclFile>, 2 * kSlots> files_;
};

}  // namespace agentlog
