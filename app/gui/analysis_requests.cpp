#include "app/gui/analysis_requests.h"

#include "app/view/shot_jump.h"

namespace fieldlens::gui {

void dispatch_analysis_requests(const view::UiRequests& requests, RequestTargets& t, AnalysisTargets a) {
  if (requests.analyse_folder) {
    a.analysis.analyse_folder(*requests.analyse_folder, t.view.params.d_unit);
    t.view.show_analysis_panel = true;
    t.view.analysis_shows_folder = true;
  }
  if (!requests.show_shot) return;
  a.pending_jump = *requests.show_shot;
  if (requests.show_shot->file != t.session.label()) {
    view::UiRequests open;
    open.open_path = requests.show_shot->file;
    dispatch_requests(open, t);  // as File > Open: the recent files, the view back to its start
  }
  carry_out_pending_jump(a.pending_jump, t.session, t.view);
}

bool carry_out_pending_jump(std::optional<view::ShotJump>& pending, const GameSession& session, view::ViewState& view) {
  if (!pending) return false;
  if (pending->file != session.label()) {  // the log did not open, or another one did since
    pending.reset();
    return false;
  }
  const bool loading = session.loading();
  if (view::jump_to_shot(view, session.source(), *pending)) {
    pending.reset();
    return true;
  }
  if (!loading) pending.reset();  // the whole log holds no such cycle
  return false;
}

}  // namespace fieldlens::gui
