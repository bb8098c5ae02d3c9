#pragma once
// The commands a monitor may send to rcssserver (protocol doc §5) and the replies it gets.
// Formatters return the command text WITHOUT the trailing NUL: the client adds it on the
// wire. Positions are metres here and 1/16 m integers on the wire (SHOWINFO_SCALE).
#include <optional>
#include <string>
#include <string_view>

#include "model/side.h"

namespace monitor {

inline constexpr int kShowInfoScale = 16;  // 1/16 m per unit in dispfoul / dispplayer

std::string format_dispinit(int version);  // "(dispinit version 5)"
std::string format_dispstart();            // kick-off: "(dispstart)"
std::string format_dispbye();              // "(dispbye)", exact, no spaces
// Drop ball at (x, y) m: "(dispfoul X Y 0)". nullopt for a non-finite position.
std::optional<std::string> format_drop_ball(double x, double y);
// Free kick for `side` (the team that gets the kick): "(dispfoul X Y 1|-1)".
std::optional<std::string> format_free_kick(double x, double y, model::Side side);
// "(dispplayer side unum X Y ang)", five integers, ang in whole degrees (not clamped:
// the server does not clamp it either). nullopt for unum outside 1..11 or non-finite input.
std::optional<std::string> format_move_player(model::Side side, int unum, double x, double y,
                                              double angle_deg);
enum class Card { Yellow, Red };
// "(dispcard side unum yellow|red)", side 1 / -1; nullopt for unum outside 1..11.
std::optional<std::string> format_card(model::Side side, int unum, Card card);
// Coach mode only: "(move (ball) x y)" in metres.
std::optional<std::string> format_move_ball(double x, double y);
// "(compression N)", N in 0..9 turns zlib on, a negative N turns it off; nullopt for N > 9.
std::optional<std::string> format_compression(int level);

// Metres to the wire's 1/16 m integer, rounded to nearest.
int to_showinfo_units(double metres);

// A reply or error from the server, wrapped `(msg T 1 "(ok ...)")` on the dedicated port
// or bare `(error ...)` from the init port.
struct ServerReply {
  enum class Kind { Ok, Error, Warning };
  Kind kind = Kind::Ok;
  std::string text;          // the inner S-expression, e.g. "(error illegal_command_form)"
  std::optional<int> cycle;  // T of the msg wrapper; nullopt for a bare reply
  bool bare() const { return !cycle.has_value(); }
  bool operator==(const ServerReply&) const = default;
};
// Recognises a reply in a text datagram (trailing NUL allowed); nullopt for anything
// else (shows, params, other msgs such as referee calls or player says).
std::optional<ServerReply> parse_server_reply(std::string_view datagram);
std::string_view reply_kind_name(ServerReply::Kind kind);  // "ok", "error", "warning"

}  // namespace monitor
