#include "monitor/binary_log_reader.h"

#include "monitor/binary_monitor.h"

namespace monitor {
namespace {

// mode + board + len + the longest message
constexpr std::size_t kLongestRecord = 2 + 4 + 2048;

}  // namespace

void BinaryLogReader::fail(std::uint64_t at, std::string what) {
  if (error_) return;
  error_ = LoadError{at, 0, "record " + std::to_string(records_ + 1) + " (byte " + std::to_string(at) +
                                "): " + std::move(what)};
}

bool BinaryLogReader::feed(std::string_view bytes) {
  if (error_) return false;
  if (!pending_.empty()) {
    // A record was cut between pieces: complete it from the front of this one.
    const std::size_t old = pending_.size();
    const std::size_t take = std::min(bytes.size(), kLongestRecord);
    pending_.append(bytes.substr(0, take));
    const std::size_t used = records_in(pending_);
    if (error_) return false;
    if (used <= old) {  // still cut: all of `bytes` went in
      pending_.erase(0, used);
      return true;
    }
    pending_.clear();
    bytes.remove_prefix(used - old);
  }
  const std::size_t used = records_in(bytes);
  if (error_) return false;
  pending_.assign(bytes.substr(used));
  return true;
}

std::optional<int> binary_log_version(std::string_view first_bytes) {
  if (first_bytes.starts_with(kBinaryLogV3Magic)) return 3;
  if (first_bytes.starts_with(kBinaryLogV2Magic)) return 2;
  if (!first_bytes.empty() && first_bytes[0] == '\0') return 1;  // a dispinfo_t's mode short
  return std::nullopt;
}

std::size_t BinaryLogReader::records_in(std::string_view bytes) {
  std::size_t at = 0;
  if (version_ == 0) {
    if (bytes.size() < kBinaryLogV3Magic.size()) return 0;
    const auto version = binary_log_version(bytes);
    if (!version) {
      fail(0, "not a binary game log (expected the header ULG and byte 2 or 3, or a v1 record)");
      return 0;
    }
    version_ = *version;
    if (version_ >= 2) {
      at = kBinaryLogV3Magic.size();
      offset_ += at;
    }
  }
  while (at < bytes.size()) {
    const auto size = version_ == 1 ? v1_record(bytes.substr(at)) : record(bytes.substr(at));
    if (!size) return at;  // fault
    if (*size == 0) break;  // cut: wait for more
    at += *size;
    offset_ += *size;
    ++records_;
  }
  return at;
}

// v1: the log is the monitor's dispinfo_t structs back to back.
std::optional<std::size_t> BinaryLogReader::v1_record(std::string_view bytes) {
  if (bytes.size() < kDispInfoV1Bytes) return 0;
  const DecodeOutcome out = apply_binary_datagram(bytes.substr(0, kDispInfoV1Bytes), 1, timeline_);
  if (out.kind == DecodeOutcome::Error) {
    fail(offset_, out.detail + " (of the record)");
    return std::nullopt;
  }
  return kDispInfoV1Bytes;
}

std::optional<std::size_t> BinaryLogReader::record(std::string_view bytes) {
  if (bytes.size() < 2) return 0;
  const int mode = big_endian_i16(bytes, 0);
  const std::string_view body = bytes.substr(2);
  auto sized = [&](std::size_t payload) -> std::optional<std::size_t> {
    return body.size() < payload ? std::optional<std::size_t>(0) : std::nullopt;
  };
  auto bad = [&](const DecodeError& e, std::string_view what) -> std::optional<std::size_t> {
    fail(offset_, std::string(what) + ": " + e.message + " (at byte " + std::to_string(offset_ + 2 + e.offset) + ")");
    return std::nullopt;
  };
  if (version_ == 2 && mode != static_cast<int>(DispMode::Show) && mode != static_cast<int>(DispMode::Msg)) {
    fail(offset_, "mode " + std::to_string(mode) + " is not a v2 log record");
    return std::nullopt;
  }
  switch (static_cast<DispMode>(mode)) {
    case DispMode::Show: {
      if (version_ == 2) {  // showinfo_t, with its own play mode and teams
        if (auto wait = sized(kShowInfoV1Bytes)) return wait;
        thread_local model::WorldState shown;
        if (auto e = decode_showinfo_v1(body, shown)) return bad(*e, "show");
        timeline_.append_show(shown);
        return 2 + kShowInfoV1Bytes;
      }
      if (auto wait = sized(kShortShowInfoV2Bytes)) return wait;
      thread_local model::WorldState world;
      world.play_mode = mode_.value_or(timeline_.current_play_mode());
      world.teams = teams_.value_or(timeline_.current_teams());
      if (auto e = decode_short_showinfo_v2(body, world)) return bad(*e, "show");
      mode_.reset();
      teams_.reset();
      timeline_.append_show(world);
      return 2 + kShortShowInfoV2Bytes;
    }
    case DispMode::PlayMode: {
      if (auto wait = sized(1)) return wait;
      const int id = static_cast<unsigned char>(body[0]);
      const auto pm = model::play_mode_from_id(id);
      if (!pm) return bad(DecodeError{0, "play mode " + std::to_string(id) + " is not one rcssserver has"}, "playmode");
      mode_ = *pm;
      return 3;
    }
    case DispMode::Team: {
      if (auto wait = sized(kTeamPairBytes)) return wait;
      std::array<model::Team, 2> teams;
      if (auto e = decode_team_pair(body, teams)) return bad(*e, "team");
      teams_ = std::move(teams);
      return 2 + kTeamPairBytes;
    }
    case DispMode::Msg: {
      if (body.size() < 4) return 0;
      const int board = big_endian_i16(body, 0), len = big_endian_i16(body, 2);
      if (len < 0 || len > 2048)
        return bad(DecodeError{2, "message length " + std::to_string(len) + " (at most 2048)"}, "msg");
      if (auto wait = sized(4 + static_cast<std::size_t>(len))) return wait;
      std::string_view text = body.substr(4, static_cast<std::size_t>(len));
      text = text.substr(0, text.find('\0'));
      const int cycle = timeline_.empty() ? 0 : timeline_.key(timeline_.size() - 1).cycle;
      if (auto change = parse_change_player_type(text, cycle)) timeline_.set_player_type_of(*change);
      timeline_.add_message(ServerMessage{cycle, board, std::string(text), 0});
      return 2 + 4 + static_cast<std::size_t>(len);
    }
    case DispMode::ServerParams:
    case DispMode::PlayerParams: {
      const bool server = mode == static_cast<int>(DispMode::ServerParams);
      if (auto wait = sized(server ? kServerParamsBytes : kPlayerParamsBytes)) return wait;
      model::ParamSet numbers;
      if (server) {
        if (auto e = decode_server_params(body, numbers)) return bad(*e, "server params");
        timeline_.set_server_params(std::move(numbers), {});
        return 2 + kServerParamsBytes;
      }
      if (auto e = decode_player_params(body, numbers)) return bad(*e, "player params");
      timeline_.set_player_params(std::move(numbers), {});
      return 2 + kPlayerParamsBytes;
    }
    case DispMode::PlayerType: {
      if (auto wait = sized(kPlayerTypeBytes)) return wait;
      model::ParamSet numbers;
      if (auto e = decode_player_type(body, numbers)) return bad(*e, "player type");
      const model::PlayerType type = player_type_from(numbers);
      if (type.id < 0 || type.id > 1000)
        return bad(DecodeError{0, "id " + std::to_string(type.id) + " out of range"}, "player type");
      timeline_.set_player_type(type, std::move(numbers));
      return 2 + kPlayerTypeBytes;
    }
    default: break;
  }
  // The payload's size depends on the mode: past an unknown one nothing can be read.
  fail(offset_, "mode " + std::to_string(mode) + " is not a v" + std::to_string(version_) + " log record");
  return std::nullopt;
}

void BinaryLogReader::flush_pending() {
  // A play mode or team record after the last show: note it like a text log line.
  const int cycle = timeline_.empty() ? 0 : timeline_.key(timeline_.size() - 1).cycle;
  if (mode_) timeline_.note_play_mode(cycle, *mode_);
  if (teams_) timeline_.note_teams(cycle, (*teams_)[0], (*teams_)[1]);
  mode_.reset();
  teams_.reset();
}

bool BinaryLogReader::finish() {
  if (error_) return false;
  if (version_ == 0) {
    fail(0, "not a binary game log (shorter than its header)");
    return false;
  }
  flush_pending();
  if (!pending_.empty()) {
    const int mode = pending_.size() >= 2 ? big_endian_i16(pending_, 0) : -1;
    fail(offset_, "cut: " + std::to_string(pending_.size()) + " bytes of a record" +
                      (mode >= 0 ? " of mode " + std::to_string(mode) : std::string()) + " at the end of the log");
    return false;
  }
  return true;
}

}  // namespace monitor
