#include "app/gui/game_session.h"

#include <cstdio>

#include <malloc.h>

#include "app/view/game_loading.h"
#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "text/safe_text.h"

namespace fieldlens::gui {
namespace {

std::string game_label(const monitor::Timeline& timeline) {
  const monitor::LogSummary s = monitor::summarize(timeline);
  // The server's bytes, shown in a menu: valid UTF-8, controls escaped, long names cut.
  const auto team = [](const std::string& name) {
    return name.empty() ? std::string("?") : text::terminal_safe(text::shortened(name, 40));
  };
  return team(s.left_team) + " " + std::to_string(s.left_score) + " - " + std::to_string(s.right_score) + " " +
         team(s.right_team) + ", cycles " + std::to_string(s.first_cycle) + ".." + std::to_string(s.last_cycle) +
         " (" + std::to_string(s.shows) + " shows)";
}

}  // namespace

GameSession::GameSession()
    : timeline_(std::make_shared<monitor::Timeline>()),
      source_(std::make_unique<view::TimelineSource>(timeline_)),
      pending_error_(std::make_shared<std::optional<std::string>>()) {}

GameSession::~GameSession() {
  disconnect();
  join_loader();
}

void GameSession::join_loader() {
  if (loader_.joinable()) loader_.join();
}

void GameSession::replace(std::shared_ptr<monitor::Timeline> timeline, std::string label) {
  timeline_ = std::move(timeline);
  source_ = std::make_unique<view::TimelineSource>(timeline_);
  label_ = std::move(label);
}

void GameSession::open_sample() {
  disconnect();
  join_loader();
  debug_ = DebugPort{};  // another source: the live agents' messages go with the live game
  monitor::LoadResult r = view::load_sample();
  if (r.error) *pending_error_ = "sample: " + r.error->message;
  replace(r.timeline, view::sample_name());
}

void GameSession::open_world(const model::WorldState& world, const model::FieldGeometry& field,
                             const model::PlayerTypes& types, std::string label) {
  disconnect();
  join_loader();
  debug_ = DebugPort{};  // another source: the live agents' messages go with the live game
  replace(view::world_timeline(world, field, types), std::move(label));
}

bool GameSession::open_log(const std::string& path, std::string& error, unsigned parse_threads) {
  // Only the open is checked here; reading and parsing happen on the loader thread, so the
  // window comes up meanwhile (launch time, 94444cc:BENCHMARKS.md "App: frames").
  std::optional<view::LogFile> file = view::LogFile::open(path, error);
  if (!file) return false;
  disconnect();
  join_loader();
  debug_ = DebugPort{};  // another source: the live agents' messages go with the live game
  auto timeline = std::make_shared<monitor::Timeline>();
  replace(timeline, path);
  loading_ = true;
  auto pending = pending_error_;
  loader_ = std::thread([file = std::move(*file), timeline, pending, path, parse_threads, loaded = on_loaded_,
                         this]() mutable {
    std::string error;
    if (!file.load(error)) *pending = error;
    else if (const monitor::LoadResult r = monitor::load_rcg_bytes_into(file.bytes(), timeline, {}, parse_threads);
             r.error)
      *pending = path + ": " + r.error->message;
    loading_ = false;
    if (loaded) loaded();
    // The inflated text (~30 MB for game1) went back to malloc, which keeps what is freed
    // (app/render/keep_freed_memory.h): hand it to the kernel now that the log is in.
    malloc_trim(0);
  });
  return true;
}

bool GameSession::connect(const std::string& host_port, std::string& error, int monitor_version,
                          std::chrono::milliseconds silence) {
  const monitor::EndpointParse endpoint = monitor::parse_endpoint(host_port, 6000);
  if (!endpoint.endpoint) {
    error = endpoint.error;
    return false;
  }
  disconnect();
  join_loader();
  auto games = std::make_shared<monitor::LiveGames>(kEarlierGamesKept);
  monitor::MonitorClientOptions options;
  options.server = *endpoint.endpoint;
  options.version = monitor_version;
  options.silence_threshold = silence;
  options.reconnect = auto_reconnect_;
  auto client = std::make_unique<monitor::MonitorClient>(options, monitor::live_games_sink(games),
                                                          monitor::live_games_new_game(games));
  if (!client->start()) {
    error = "cannot connect: " + client->status().last_error;
    return false;
  }
  server_label_ = monitor::to_string(*endpoint.endpoint);
  games_ = games;
  games_taken_ = games_->count();
  live_ = games_->newest();
  replace(live_, "live " + server_label_);
  client_ = std::move(client);
  open_debug(endpoint.endpoint->ip);
  return true;
}

void GameSession::open_debug(std::uint32_t server_ip) {
  debug_ = DebugPort{};  // a new connection: the last one's agent messages go
  if (!debug_bind_) return;
  std::string error;
  debug_ = open_debug_port(*debug_bind_, server_ip, error);
  if (!debug_.store) *pending_error_ = error + "; the live session goes on without the agents' messages";
}

std::optional<monitor::UdpEndpoint> GameSession::debug_endpoint() const {
  if (!debug_.receiver) return std::nullopt;
  return debug_.receiver->local_endpoint();
}

void GameSession::keep_earlier_game(std::shared_ptr<monitor::Timeline> timeline) {
  if (!timeline || timeline->empty()) return;
  earlier_.push_back(EarlierGame{timeline, game_label(*timeline)});
  if (earlier_.size() > kEarlierGamesKept) earlier_.pop_front();  // (still shown if it is on screen)
}

bool GameSession::follow_new_game() {
  if (!games_) return false;
  const std::size_t count = games_->count();
  if (count <= games_taken_) return false;
  const bool was_live = live();
  // Every game before the newest has ended: its timeline is complete.
  for (std::size_t i = games_taken_ - 1; i + 1 < count; ++i) keep_earlier_game(games_->game(i).timeline);
  games_taken_ = count;
  const std::shared_ptr<monitor::Timeline> ended = live_;
  live_ = games_->newest();
  if (writer_ && recorded_ == ended) {  // the recording follows the live game into a new file
    stop_recording();
    const std::string next = monitor::numbered_log_path(recording_first_path_, ++recording_game_);
    auto writer = std::make_unique<monitor::RcgWriter>();
    if (writer->open(next, next.ends_with(".gz"))) {
      std::fprintf(stderr, "fieldlens: new game: recording to %s\n", text::terminal_safe(next).c_str());
      writer_ = std::move(writer);
      recorded_ = live_;
      recording_path_ = next;
    } else {
      std::fprintf(stderr, "fieldlens: cannot record to %s: %s\n", text::terminal_safe(next).c_str(),
                   text::terminal_safe(writer->error()).c_str());
    }
  }
  if (!was_live) return false;
  replace(live_, "live " + server_label_);
  return true;
}

std::vector<std::string> GameSession::earlier_games() const {
  std::vector<std::string> labels;
  for (const EarlierGame& g : earlier_) labels.push_back(g.label);
  return labels;
}

bool GameSession::show_earlier_game(std::size_t index) {
  if (index >= earlier_.size()) return false;
  join_loader();
  replace(earlier_[index].timeline, "earlier game: " + earlier_[index].label);
  return true;
}

std::optional<std::size_t> GameSession::shown_earlier_game() const {
  for (std::size_t i = 0; i < earlier_.size(); ++i)
    if (earlier_[i].timeline == timeline_) return i;
  return std::nullopt;
}

void GameSession::back_to_live() {
  if (client_ && live_ && timeline_ != live_) replace(live_, "live " + server_label_);
}

bool GameSession::start_recording(const std::string& path, std::string& error) {
  stop_recording();
  auto writer = std::make_unique<monitor::RcgWriter>();
  const bool gzip = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  if (!writer->open(path, gzip)) {
    error = "cannot record to " + path + ": " + writer->error();
    return false;
  }
  writer_ = std::move(writer);
  recorded_ = timeline_;
  recording_path_ = recording_first_path_ = path;
  recording_game_ = 1;
  sync_recording();
  return true;
}

void GameSession::sync_recording() {
  if (writer_ && !writer_->sync(*recorded_)) {
    std::fprintf(stderr, "fieldlens: recording %s: %s; stopped\n", text::terminal_safe(recording_path_).c_str(),
                 text::terminal_safe(writer_->error()).c_str());
    writer_.reset();
  }
}

void GameSession::stop_recording() {
  if (!writer_) return;
  writer_->sync(*recorded_);
  if (writer_->close())
    std::fprintf(stderr, "fieldlens: recorded %zu shows to %s\n", writer_->shows_written(),
                 text::terminal_safe(recording_path_).c_str());
  else
    std::fprintf(stderr, "fieldlens: recording %s: %s\n", text::terminal_safe(recording_path_).c_str(),
                 text::terminal_safe(writer_->error()).c_str());
  writer_.reset();
}

void GameSession::disconnect() {
  stop_recording();
  if (!client_) return;
  client_->stop();
  client_.reset();
  debug_.receiver.reset();  // the port closes; what it received stays readable
  keep_earlier_game(live_);  // the game that was live is now one of the earlier ones
  games_.reset();
  live_.reset();
}

bool GameSession::send(const std::string& command) { return client_ && client_->send(command); }

std::vector<monitor::ServerReply> GameSession::take_replies() {
  return client_ ? client_->take_replies() : std::vector<monitor::ServerReply>{};
}

std::optional<std::string> GameSession::take_error() {
  if (loading_) return std::nullopt;
  std::optional<std::string> e;
  e.swap(*pending_error_);
  return e;
}

std::string GameSession::status_line() const {
  if (client_) {
    const monitor::ClientStatus s = client_->status();
    const std::string earlier = live() ? "" : " (an earlier game on screen)";
    if (s.state == monitor::ConnectionState::Connected) {
      char buf[128];
      const double ms = s.reply_rtt_ms ? *s.reply_rtt_ms : s.handshake_rtt_ms.value_or(0);
      std::snprintf(buf, sizeof buf, "connected to %s, %.0f ms", server_label_.c_str(), ms);
      return buf + earlier;
    }
    if (s.state == monitor::ConnectionState::Disconnected)
      return "disconnected from " + server_label_ + (s.last_error.empty() ? "" : ": " + s.last_error);
    return "waiting for server " + server_label_ + " ...";
  }
  if (loading_) return "loading ... " + std::to_string(timeline_->size()) + " shows";
  return "";
}

}  // namespace fieldlens::gui
