#pragma once
// The Analysis panel's requests in the window: File > Analyse folder starts the folder's
// analysis; a click on a shot jumps there, opening the shot's log first when another is on
// screen (the jump then waits until the loading log holds the kick's show).
#include <optional>

#include "app/gui/request_dispatch.h"
#include "app/view/frame_status.h"
#include "app/view/shot_analysis.h"

namespace fieldlens::gui {

struct AnalysisTargets {
  view::ShotAnalysis& analysis;
  std::optional<view::ShotJump>& pending_jump;
};

void dispatch_analysis_requests(const view::UiRequests& requests, RequestTargets& targets, AnalysisTargets analysis);

// Once a loop turn: the pending jump carried out once the session's source holds it, dropped
// when another log is on screen or the log loaded without that cycle. True when it moved the view.
bool carry_out_pending_jump(std::optional<view::ShotJump>& pending, const GameSession& session, view::ViewState& view);

}  // namespace fieldlens::gui
