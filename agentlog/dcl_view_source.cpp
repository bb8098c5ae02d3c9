#include "agentlog/dcl_view_source.h"

#include "agentlog/agent_files.h"
#include "agentlog/agent_frame.h"

namespace agentlog {
namespace {

std::optional<std::size_t> slot(model::Side side, int unum, int slots) {
  if (unum < 1 || unum > slots) return std::nullopt;
  return static_cast<std::size_t>(model::side_index(side) * slots + unum - 1);
}

}  // namespace

void DclViewSource::add(model::Side side, int unum, std::shared_ptr<const DclFile> dcl) {
  if (const auto i = slot(side, unum, kSlots)) files_[*i] = std::move(dcl);
}

const DclFile* DclViewSource::file(model::Side side, int unum) const {
  const auto i = slot(side, unum, kSlots);
  return i ? files_[*i].get() : nullptr;
}

bool DclViewSource::empty() const {
  for (const auto& f : files_)
    if (f) return false;
  return true;
}

std::optional<DebugView> DclViewSource::view(model::Side side, int unum, int cycle) const {
  const DclFile* dcl = file(side, unum);
  if (dcl == nullptr) return std::nullopt;
  const auto records = dcl->cycle_records(cycle);
  if (records.empty()) return std::nullopt;
  // The last stopped step: the one the show of the cycle follows.
  DebugView v = dcl->decode(records.back());
  // The file's side is the one it was added under; the self token only confirms it.
  to_server_frame(v, side);
  return v;
}

}  // namespace agentlog
