#include "app/gui/request_dispatch.h"

#include <cstdio>
#include <ctime>

#include "app/gui/scene_requests.h"
#include "app/gui/server_apply.h"
#include "monitor/monitor_commands.h"

namespace fieldlens::gui {
namespace {

void report(const std::string& message) {
  if (!message.empty()) std::fprintf(stderr, "fieldlens: %s\n", message.c_str());
}

void open_log(const std::string& path, RequestTargets& t) {
  std::string error;
  if (!t.session.open_log(path, error)) return report(error);
  add_recent(t.settings, path);
  t.view.current = 0;
  t.view.playing = false;
  forget_what_if(t.view);
}

void connect(RequestTargets& t) {
  std::string error;
  if (!t.session.connect(t.connect_host, error, t.monitor_version)) report(error);
  t.view.follow_live = true;
  if (t.session.live()) forget_what_if(t.view);
}

void toggle_record(GameSession& session) {
  if (session.recording()) return session.stop_recording();
  const std::string name = recording_file_name();
  std::string error;
  if (session.start_recording(name, error)) report("recording to " + name);
  else report(error);
}

void drop_ball(RequestTargets& t) {
  if (t.session.source().size() == 0) return;
  const model::Vec2 b = t.shown.ball.position;
  if (auto command = monitor::format_drop_ball(b.x(), b.y())) t.session.send(*command);
}

}  // namespace

std::string recording_file_name() {
  char name[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(name, sizeof name, "fieldlens-%Y%m%d-%H%M%S.rcg.gz", std::localtime(&t));
  return name;
}

void dispatch_requests(const view::UiRequests& requests, RequestTargets& t) {
  if (requests.open_path) open_log(*requests.open_path, t);
  if (requests.connect) connect(t);
  if (requests.apply_what_if) {
    t.status.server_reply = apply_to_server(t.session, t.view.what_if.layer(), t.shown);
    report(t.status.server_reply);
  }
  if (requests.open_sandbox) report(open_sandbox(t.session, t.view, (*requests.open_sandbox)[0], (*requests.open_sandbox)[1]));
  if (requests.open_scene) report(open_scene(t.session, t.view, *requests.open_scene));
  if (requests.save_scene) {
    const std::string e = save_scene(t.session, t.view, *requests.save_scene);
    report(e.empty() ? "saved scene " + *requests.save_scene : e);
  }
  if (requests.show_earlier_game && t.session.show_earlier_game(*requests.show_earlier_game)) {
    t.view.current = 0;
    t.view.playing = false;
    forget_what_if(t.view);
  }
  if (requests.back_to_live) {
    t.session.back_to_live();
    t.view.follow_live = true;
    forget_what_if(t.view);
  }
  if (requests.disconnect) t.session.disconnect();
  if (requests.kick_off) t.session.send(monitor::format_dispstart());
  if (requests.drop_ball) drop_ball(t);
  if (requests.referee_command && t.referee) {
    t.status.server_reply = t.referee->send(t.session, *requests.referee_command);
    report(t.status.server_reply);
  }
  if (requests.toggle_record) toggle_record(t.session);
}

}  // namespace fieldlens::gui
