#include "app/gui/game_session.h"

#include <cstdio>

#include <malloc.h>

#include "app/view/game_loading.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::gui {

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
  monitor::LoadResult r = view::load_sample();
  if (r.error) *pending_error_ = "sample: " + r.error->message;
  replace(r.timeline, view::sample_name());
}

void GameSession::open_world(const model::WorldState& world, const model::FieldGeometry& field,
                             const model::PlayerTypes& types, std::string label) {
  disconnect();
  join_loader();
  replace(view::world_timeline(world, field, types), std::move(label));
}

bool GameSession::open_log(const std::string& path, std::string& error, unsigned parse_threads) {
  // Only the open is checked here; reading and parsing happen on the loader thread, so the
  // window comes up meanwhile (launch time, BENCHMARKS.md "App: frames").
  std::optional<view::LogFile> file = view::LogFile::open(path, error);
  if (!file) return false;
  disconnect();
  join_loader();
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

bool GameSession::connect(const std::string& host_port, std::string& error, int monitor_version) {
  const monitor::EndpointParse endpoint = monitor::parse_endpoint(host_port, 6000);
  if (!endpoint.endpoint) {
    error = endpoint.error;
    return false;
  }
  disconnect();
  join_loader();
  auto timeline = std::make_shared<monitor::Timeline>();
  monitor::MonitorClientOptions options;
  options.server = *endpoint.endpoint;
  options.version = monitor_version;
  auto client = std::make_unique<monitor::MonitorClient>(options, monitor::timeline_sink(timeline));
  if (!client->start()) {
    error = "cannot connect: " + client->status().last_error;
    return false;
  }
  server_label_ = monitor::to_string(*endpoint.endpoint);
  replace(timeline, "live " + server_label_);
  client_ = std::move(client);
  return true;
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
  recording_path_ = path;
  sync_recording();
  return true;
}

void GameSession::sync_recording() {
  if (writer_ && !writer_->sync(*timeline_)) {
    std::fprintf(stderr, "fieldlens: recording %s: %s; stopped\n", recording_path_.c_str(), writer_->error().c_str());
    writer_.reset();
  }
}

void GameSession::stop_recording() {
  if (!writer_) return;
  writer_->sync(*timeline_);
  if (writer_->close())
    std::fprintf(stderr, "fieldlens: recorded %zu shows to %s\n", writer_->shows_written(), recording_path_.c_str());
  else
    std::fprintf(stderr, "fieldlens: recording %s: %s\n", recording_path_.c_str(), writer_->error().c_str());
  writer_.reset();
}

void GameSession::disconnect() {
  stop_recording();
  if (client_) client_->stop();
  client_.reset();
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
    if (s.state == monitor::ConnectionState::Connected) {
      char buf[128];
      const double ms = s.reply_rtt_ms ? *s.reply_rtt_ms : s.handshake_rtt_ms.value_or(0);
      std::snprintf(buf, sizeof buf, "connected to %s, %.0f ms", server_label_.c_str(), ms);
      return buf;
    }
    if (s.state == monitor::ConnectionState::Disconnected)
      return "disconnected from " + server_label_ + (s.last_error.empty() ? "" : ": " + s.last_error);
    return "waiting for server " + server_label_ + " ...";
  }
  if (loading_) return "loading ... " + std::to_string(timeline_->size()) + " shows";
  return "";
}

}  // namespace fieldlens::gui
