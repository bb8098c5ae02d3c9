#include "monitor/monitor_commands.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace monitor {
namespace {

bool finite(double a, double b) { return std::isfinite(a) && std::isfinite(b); }

std::string number(double v) {
  if (v == 0) v = 0;  // no "-0" on the wire
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string dispfoul(double x, double y, int side) {
  return "(dispfoul " + std::to_string(to_showinfo_units(x)) + " " +
         std::to_string(to_showinfo_units(y)) + " " + std::to_string(side) + ")";
}

std::string_view trim_nul(std::string_view s) {
  while (!s.empty() && (s.back() == '\0' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

std::optional<ServerReply::Kind> kind_of(std::string_view inner) {
  if (inner.starts_with("(ok ") || inner == "(ok)") return ServerReply::Kind::Ok;
  if (inner.starts_with("(error ") || inner == "(error)") return ServerReply::Kind::Error;
  if (inner.starts_with("(warning ")) return ServerReply::Kind::Warning;
  return std::nullopt;
}

}  // namespace

int to_showinfo_units(double metres) {
  const double units = std::round(metres * kShowInfoScale);
  // Far outside the pitch is clipped by the server anyway; keep the int in range.
  if (units > 1e6) return 1000000;
  if (units < -1e6) return -1000000;
  return static_cast<int>(units);
}

std::string format_dispinit(int version) {
  return "(dispinit version " + std::to_string(version) + ")";
}
std::string format_dispstart() { return "(dispstart)"; }
std::string format_dispbye() { return "(dispbye)"; }

std::optional<std::string> format_drop_ball(double x, double y) {
  if (!finite(x, y)) return std::nullopt;
  return dispfoul(x, y, 0);
}

std::optional<std::string> format_free_kick(double x, double y, model::Side side) {
  if (!finite(x, y)) return std::nullopt;
  return dispfoul(x, y, static_cast<int>(side));
}

std::optional<std::string> format_card(model::Side side, int unum, Card card) {
  if (unum < 1 || unum > 11) return std::nullopt;
  return "(dispcard " + std::to_string(static_cast<int>(side)) + " " + std::to_string(unum) +
         (card == Card::Yellow ? " yellow)" : " red)");
}

std::optional<std::string> format_move_player(model::Side side, int unum, double x, double y,
                                              double angle_deg) {
  if (unum < 1 || unum > 11 || !finite(x, y) || !std::isfinite(angle_deg)) return std::nullopt;
  const double ang = std::round(angle_deg);
  if (std::abs(ang) > 1e6) return std::nullopt;
  return "(dispplayer " + std::to_string(static_cast<int>(side)) + " " + std::to_string(unum) +
         " " + std::to_string(to_showinfo_units(x)) + " " + std::to_string(to_showinfo_units(y)) +
         " " + std::to_string(static_cast<int>(ang)) + ")";
}

std::optional<std::string> format_move_ball(double x, double y) {
  if (!finite(x, y)) return std::nullopt;
  return "(move (ball) " + number(x) + " " + number(y) + ")";
}

std::optional<std::string> format_compression(int level) {
  if (level > 9) return std::nullopt;
  return "(compression " + std::to_string(level) + ")";
}

std::optional<ServerReply> parse_server_reply(std::string_view datagram) {
  const std::string_view text = trim_nul(datagram);
  if (const auto kind = kind_of(text)) return ServerReply{*kind, std::string(text), std::nullopt};
  // (msg T B "(ok ...)"): the text is not escaped, so take everything between the first
  // quote and the closing `")`.
  if (!text.starts_with("(msg ")) return std::nullopt;
  std::string_view rest = text.substr(5);
  int cycle = 0;
  const auto [after_cycle, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), cycle);
  if (ec != std::errc{}) return std::nullopt;
  rest.remove_prefix(static_cast<std::size_t>(after_cycle - rest.data()));
  const auto quote = rest.find('"');
  if (quote == std::string_view::npos || !text.ends_with("\")")) return std::nullopt;
  const std::string_view board = rest.substr(0, quote);
  if (board.find_first_not_of(" 0123456789") != std::string_view::npos) return std::nullopt;
  const std::string_view inner = rest.substr(quote + 1, rest.size() - quote - 1 - 2);
  const auto kind = kind_of(inner);
  if (!kind) return std::nullopt;
  return ServerReply{*kind, std::string(inner), cycle};
}

std::string_view reply_kind_name(ServerReply::Kind kind) {
  switch (kind) {
    case ServerReply::Kind::Ok: return "ok";
    case ServerReply::Kind::Error: return "error";
    case ServerReply::Kind::Warning: return "warning";
  }
  return "?";
}

}  // namespace monitor
