#include "monitor/rcg_writer.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cstring>

namespace monitor {
namespace {

// Shortest text that reads back as the same double ("-49.1263", "1e-04", "130600").
void put_number(std::string& out, double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  if (ec != std::errc()) {
    out += '0';
    return;
  }
  out.append(buf, end);
}

void put_int(std::string& out, long long v) {
  char buf[24];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  (void)ec;
  out.append(buf, end);
}

void put_hex_state(std::string& out, std::uint32_t state) {
  if (state == 0) {
    out += '0';
    return;
  }
  char buf[16];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), state, 16);
  (void)ec;
  out += "0x";
  out.append(buf, end);
}

void put_team_name(std::string& out, const std::string& name) { out += name.empty() ? "null" : name; }

// One `(name value)` pair of a parameter line.
void put_named_number(std::string& out, std::string_view name, double value) {
  out += '(';
  out += name;
  out += ' ';
  put_number(out, value);
  out += ')';
}

void put_params(std::string& out, std::string_view head, const model::ParamSet& numbers,
                const StringParams& strings) {
  out += '(';
  out += head;
  auto n = numbers.values.begin();
  auto s = strings.begin();
  // Merged in name order, as the server prints them.
  while (n != numbers.values.end() || s != strings.end()) {
    const bool take_number = s == strings.end() || (n != numbers.values.end() && n->first < s->first);
    if (take_number) {
      put_named_number(out, n->first, n->second);
      ++n;
    } else {
      out += '(';
      out += s->first;
      out += " \"";
      out += s->second;
      out += "\")";
      ++s;
    }
  }
  out += ")\n";
}

void put_player_type(std::string& out, const model::PlayerType& type, const model::ParamSet& all) {
  if (!all.values.empty()) {
    out += "(player_type (id ";
    put_int(out, type.id);
    out += ')';
    for (const auto& [name, value] : all.values)
      if (name != "id") put_named_number(out, name, value);
    out += ")\n";
    return;
  }
  const std::pair<const char*, double> fields[] = {
      {"player_speed_max", type.player_speed_max}, {"stamina_inc_max", type.stamina_inc_max},
      {"player_decay", type.player_decay},         {"inertia_moment", type.inertia_moment},
      {"dash_power_rate", type.dash_power_rate},   {"player_size", type.player_size},
      {"kickable_margin", type.kickable_margin},   {"kick_rand", type.kick_rand},
      {"extra_stamina", type.extra_stamina},       {"effort_max", type.effort_max},
      {"effort_min", type.effort_min},             {"kick_power_rate", type.kick_power_rate},
      {"foul_detect_probability", type.foul_detect_probability},
      {"catchable_area_l_stretch", type.catchable_area_l_stretch}};
  out += "(player_type (id ";
  put_int(out, type.id);
  out += ')';
  for (const auto& [name, value] : fields) put_named_number(out, name, value);
  out += ")\n";
}

void put_teams_line(std::string& out, int cycle, const model::Team& l, const model::Team& r) {
  out += "(team ";
  put_int(out, cycle);
  out += ' ';
  put_team_name(out, l.name);
  out += ' ';
  put_team_name(out, r.name);
  out += ' ';
  put_int(out, l.score);
  out += ' ';
  put_int(out, r.score);
  if (l.penalties || r.penalties) {
    const model::PenaltyScore pl = l.penalties.value_or(model::PenaltyScore{});
    const model::PenaltyScore pr = r.penalties.value_or(model::PenaltyScore{});
    for (int v : {pl.scored, pl.missed, pr.scored, pr.missed}) {
      out += ' ';
      put_int(out, v);
    }
  }
  out += ")\n";
}

void put_show(std::string& out, const model::WorldState& w) {
  out += "(show ";
  put_int(out, w.cycle);
  out += " ((b) ";
  put_number(out, w.ball.position.x());
  out += ' ';
  put_number(out, w.ball.position.y());
  out += ' ';
  put_number(out, w.ball.velocity.x());
  out += ' ';
  put_number(out, w.ball.velocity.y());
  out += ')';
  for (const model::Player& p : w.players) {
    out += " ((";
    out += model::side_char(p.side);
    out += ' ';
    put_int(out, p.unum);
    out += ") ";
    put_int(out, p.type_id);
    out += ' ';
    put_hex_state(out, p.state);
    for (double v : {p.position.x(), p.position.y(), p.velocity.x(), p.velocity.y(), p.body_deg,
                     p.neck_deg}) {
      out += ' ';
      put_number(out, v);
    }
    if (p.point_to) {
      out += ' ';
      put_number(out, p.point_to->x());
      out += ' ';
      put_number(out, p.point_to->y());
    }
    out += p.view_high ? " (v h " : " (v l ";
    put_number(out, p.view_width_deg);
    out += ") (fp ";
    put_number(out, p.focus_dist);
    out += ' ';
    put_number(out, p.focus_dir_deg);
    out += ") (s ";
    put_number(out, p.stamina);
    out += ' ';
    put_number(out, p.effort);
    out += ' ';
    put_number(out, p.recovery);
    if (p.stamina_capacity >= 0) {
      out += ' ';
      put_number(out, p.stamina_capacity);
    }
    out += ')';
    if (p.attention_to) {
      out += " (f ";
      out += model::side_char(p.attention_to->side);
      out += ' ';
      put_int(out, p.attention_to->unum);
      out += ')';
    }
    out += " (c";
    for (int c : p.counters) {
      out += ' ';
      put_int(out, c);
    }
    out += "))";
  }
  out += ")\n";
}

void put_message(std::string& out, const ServerMessage& m) {
  out += "(msg ";
  put_int(out, m.cycle);
  out += ' ';
  put_int(out, m.board);
  out += " \"";
  for (char c : m.text) out += (c == '\n' || c == '\r') ? ' ' : c;  // one record per line
  out += "\")\n";
}

}  // namespace

std::string format_show_line(const model::WorldState& world) {
  std::string s;
  put_show(s, world);
  return s;
}

struct RcgWriter::Sink {
  std::FILE* file = nullptr;
  gzFile gz = nullptr;
  std::ostream* stream = nullptr;
};

RcgWriter::RcgWriter() = default;
RcgWriter::~RcgWriter() { close(); }

bool RcgWriter::is_open() const { return sink_ != nullptr; }

bool RcgWriter::open(const std::string& path, bool gzip) {
  close();
  auto sink = std::make_unique<Sink>();
  if (gzip) {
    sink->gz = gzopen(path.c_str(), "wb3");
    if (sink->gz == nullptr) {
      error_ = "cannot create '" + path + "'";
      return false;
    }
    gzbuffer(sink->gz, 1 << 17);
  } else {
    sink->file = std::fopen(path.c_str(), "wb");
    if (sink->file == nullptr) {
      error_ = "cannot create '" + path + "': " + std::strerror(errno);
      return false;
    }
  }
  sink_ = std::move(sink);
  header_written_ = false;
  params_written_ = GameParams{};
  written_types_ = 0;
  shows_written_ = play_modes_written_ = scores_written_ = messages_written_ = 0;
  error_.clear();
  return true;
}

bool RcgWriter::open_stream(std::ostream& out) {
  close();
  sink_ = std::make_unique<Sink>();
  sink_->stream = &out;
  header_written_ = false;
  params_written_ = GameParams{};
  written_types_ = 0;
  shows_written_ = play_modes_written_ = scores_written_ = messages_written_ = 0;
  error_.clear();
  return true;
}

bool RcgWriter::put(std::string_view bytes) {
  if (!sink_ || bytes.empty()) return sink_ != nullptr;
  bool ok = true;
  if (sink_->gz) {
    ok = gzwrite(sink_->gz, bytes.data(), static_cast<unsigned>(bytes.size())) ==
         static_cast<int>(bytes.size());
  } else if (sink_->file) {
    ok = std::fwrite(bytes.data(), 1, bytes.size(), sink_->file) == bytes.size();
  } else if (sink_->stream) {
    sink_->stream->write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    ok = static_cast<bool>(*sink_->stream);
  }
  if (!ok && error_.empty()) error_ = "write error";
  return ok;
}

void RcgWriter::put_new_params(std::string& out, const GameParams& params) {
  GameParams& done = params_written_;
  if (params.has_server && (!done.has_server || done.server != params.server ||
                            done.server_strings != params.server_strings)) {
    put_params(out, "server_param", params.server, params.server_strings);
    done.has_server = true;
    done.server = params.server;
    done.server_strings = params.server_strings;
  }
  if (params.has_player && (!done.has_player || done.player != params.player ||
                            done.player_strings != params.player_strings)) {
    put_params(out, "player_param", params.player, params.player_strings);
    done.has_player = true;
    done.player = params.player;
    done.player_strings = params.player_strings;
  }
  const std::size_t n = params.player_types.size();
  if (done.player_types.size() < n) {
    done.player_types.resize(n);
    done.player_type_params.resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const model::ParamSet& all = i < params.player_type_params.size() ? params.player_type_params[i] : model::ParamSet{};
    const bool fresh = i >= written_types_ || done.player_types[i] != params.player_types[i] ||
                       done.player_type_params[i] != all;
    if (!fresh) continue;
    model::PlayerType gap = model::default_player_type();
    gap.id = static_cast<int>(i);
    // A slot the timeline filled below a higher id (never sent): the reader fills it
    // the same way, and writing it would give it a field list it never had.
    const bool filler = i + 1 < n && all.values.empty() && params.player_types[i] == gap;
    if (!filler) put_player_type(out, params.player_types[i], all);
    done.player_types[i] = params.player_types[i];
    done.player_type_params[i] = all;
  }
  written_types_ = std::max(written_types_, n);
}

bool RcgWriter::sync(const Timeline& timeline) {
  if (!sink_) {
    error_ = "not open";
    return false;
  }
  std::string& out = buffer_;
  out.clear();
  if (!header_written_) {
    out += "ULG6\n";
    header_written_ = true;
  }
  put_new_params(out, timeline.params());
  const std::size_t shows = timeline.size();
  const std::vector<PlayModeChange> modes = timeline.play_mode_changes();
  const std::vector<ScoreChange> scores = timeline.score_changes();
  // Under a memory bound the oldest messages are dropped: those not written by then are gone.
  messages_written_ = std::max(messages_written_, timeline.storage_stats().messages_dropped);
  const std::vector<ServerMessage> messages = timeline.messages_from(messages_written_);
  std::size_t next_message = 0;
  // Everything recorded before show i goes out before it, in the order the log had:
  // msg lines, then playmode, then team, then the show.
  const auto flush_before = [&](std::size_t i) {
    while (next_message < messages.size() && messages[next_message].show_index <= i) {
      put_message(out, messages[next_message++]);
      ++messages_written_;
    }
    while (play_modes_written_ < modes.size() && modes[play_modes_written_].show_index <= i) {
      const PlayModeChange& c = modes[play_modes_written_++];
      out += "(playmode ";
      put_int(out, c.cycle);
      out += ' ';
      out += model::play_mode_name(c.mode);
      out += ")\n";
    }
    while (scores_written_ < scores.size() && scores[scores_written_].show_index <= i) {
      const ScoreChange& c = scores[scores_written_++];
      put_teams_line(out, c.cycle, c.left, c.right);
    }
  };
  for (; shows_written_ < shows; ++shows_written_) {
    flush_before(shows_written_);
    put_show(out, timeline.world(shows_written_));
    if (out.size() > (1 << 20)) {
      if (!put(out)) return false;
      out.clear();
    }
  }
  flush_before(shows);  // what came after the last show so far
  return put(out);
}

bool RcgWriter::close() {
  if (!sink_) return true;
  bool ok = error_.empty();
  if (sink_->gz) ok = gzclose(sink_->gz) == Z_OK && ok;
  if (sink_->file) ok = std::fclose(sink_->file) == 0 && ok;
  if (sink_->stream) {
    sink_->stream->flush();
    ok = ok && static_cast<bool>(*sink_->stream);
  }
  sink_.reset();
  if (!ok && error_.empty()) error_ = "error while closing the log";
  return ok;
}

bool write_rcg(const Timeline& timeline, const std::string& path, bool gzip, std::string* error) {
  RcgWriter w;
  bool ok = w.open(path, gzip) && w.sync(timeline);
  ok = w.close() && ok;
  if (!ok && error) *error = w.error();
  return ok;
}

bool write_rcg(const Timeline& timeline, std::ostream& out) {
  RcgWriter w;
  bool ok = w.open_stream(out) && w.sync(timeline);
  return w.close() && ok;
}

}  // namespace monitor
