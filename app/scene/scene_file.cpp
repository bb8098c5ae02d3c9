#include "app/scene/scene_file.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/scene/embedded_formations.h"
#include "model/player_state.h"
#include "text/safe_json.h"

namespace fieldlens::scene {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------- writing

std::string side_text(model::Side s) { return std::string(1, model::side_char(s)); }

json player_ref_json(model::PlayerRef r) { return {{"side", side_text(r.side)}, {"unum", r.unum}}; }

json player_json(const model::Player& p) {
  json j = {{"side", side_text(p.side)}, {"unum", p.unum}, {"type", p.type_id},
            {"state", p.state},           {"x", p.position.x()}, {"y", p.position.y()},
            {"vx", p.velocity.x()},       {"vy", p.velocity.y()}, {"body", p.body_deg},
            {"neck", p.neck_deg},         {"view_width", p.view_width_deg},
            {"view_high", p.view_high},   {"stamina", p.stamina}, {"effort", p.effort},
            {"recovery", p.recovery},     {"stamina_capacity", p.stamina_capacity},
            {"focus_dist", p.focus_dist}, {"focus_dir", p.focus_dir_deg}};
  if (p.point_to) j["point_to"] = {p.point_to->x(), p.point_to->y()};
  if (p.attention_to) j["attention_to"] = player_ref_json(*p.attention_to);
  if (std::any_of(p.counters.begin(), p.counters.end(), [](int c) { return c != 0; }))
    j["counters"] = p.counters;
  return j;
}

json team_json(const model::Team& t) {
  json j = {{"name", t.name}, {"score", t.score}};
  if (t.penalties) j["penalties"] = {{"scored", t.penalties->scored}, {"missed", t.penalties->missed}};
  return j;
}

json world_json(const model::WorldState& w) {
  json players = json::array();
  const auto empty = model::WorldState::empty_slots();
  for (std::size_t i = 0; i < w.players.size(); ++i)
    if (w.players[i].on_pitch() || w.players[i] != empty[i]) players.push_back(player_json(w.players[i]));
  return {{"cycle", w.cycle},
          {"play_mode", std::string(model::play_mode_name(w.play_mode))},
          {"teams", {team_json(w.teams[0]), team_json(w.teams[1])}},
          {"ball",
           {{"x", w.ball.position.x()}, {"y", w.ball.position.y()},
            {"vx", w.ball.velocity.x()}, {"vy", w.ball.velocity.y()}}},
          {"players", std::move(players)}};
}

json field_json(const model::FieldGeometry& f) {
  return {{"pitch_length", f.pitch_length}, {"pitch_width", f.pitch_width},
          {"pitch_margin", f.pitch_margin}, {"goal_width", f.goal_width},
          {"goal_depth", f.goal_depth}, {"penalty_area_length", f.penalty_area_length},
          {"penalty_area_width", f.penalty_area_width}, {"goal_area_length", f.goal_area_length},
          {"goal_area_width", f.goal_area_width}, {"center_circle_radius", f.center_circle_radius},
          {"corner_arc_radius", f.corner_arc_radius},
          {"penalty_spot_distance", f.penalty_spot_distance}, {"ball_size", f.ball_size}};
}

json player_type_json(const model::PlayerType& t) {
  return {{"id", t.id}, {"player_speed_max", t.player_speed_max},
          {"stamina_inc_max", t.stamina_inc_max}, {"player_decay", t.player_decay},
          {"inertia_moment", t.inertia_moment}, {"dash_power_rate", t.dash_power_rate},
          {"player_size", t.player_size}, {"kickable_margin", t.kickable_margin},
          {"kick_rand", t.kick_rand}, {"extra_stamina", t.extra_stamina},
          {"effort_max", t.effort_max}, {"effort_min", t.effort_min},
          {"kick_power_rate", t.kick_power_rate},
          {"foul_detect_probability", t.foul_detect_probability},
          {"catchable_area_l_stretch", t.catchable_area_l_stretch}};
}

json params_json(const model::ModelParams& p) {
  json j = {{"shoot_threshold", p.shoot_threshold}, {"d_unit", p.d_unit},
            {"xi_triangle_rule", p.xi_triangle_rule}, {"xi_press_rule", p.xi_press_rule},
            {"press_radius", p.press_radius}, {"trust_threshold", p.trust_threshold},
            {"dribble_directions", p.dribble_directions}, {"dribble_radius", p.dribble_radius},
            {"gradient_step", p.gradient_step}};
  j["kick_override"] = p.kick_override
                           ? json{{"f", p.kick_override->f}, {"f_max", p.kick_override->f_max}}
                           : json(nullptr);
  return j;
}

json what_if_json(const model::WhatIfLayer& w) {
  json ball = json::object();
  if (w.ball.position) {
    ball["x"] = w.ball.position->x();
    ball["y"] = w.ball.position->y();
  }
  if (w.ball.velocity) {
    ball["vx"] = w.ball.velocity->x();
    ball["vy"] = w.ball.velocity->y();
  }
  json players = json::array();
  for (const model::PlayerEdit& e : w.players) {
    json j = player_ref_json(e.player);
    if (e.position) {
      j["x"] = e.position->x();
      j["y"] = e.position->y();
    }
    if (e.body_deg) j["body"] = *e.body_deg;
    players.push_back(std::move(j));
  }
  json added = json::array();
  for (const model::Player& p : w.added) added.push_back(player_json(p));
  json removed = json::array();
  for (const model::PlayerRef& r : w.removed) removed.push_back(player_ref_json(r));
  return {{"ball", std::move(ball)}, {"players", std::move(players)}, {"added", std::move(added)},
          {"removed", std::move(removed)}};
}

// ---------------------------------------------------------------- reading

struct SceneError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw SceneError{path, message};
}

std::string at(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string at(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

const json& object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "expected an object");
  return j;
}
const json& array(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, "expected an array");
  return j;
}
const json* find(const json& obj, std::string_view key) {
  const auto it = obj.find(key);
  return it == obj.end() || it->is_null() ? nullptr : &*it;
}
const json& required(const json& obj, std::string_view key, const std::string& path) {
  const json* j = find(obj, key);
  if (!j) fail(at(path, key), "missing");
  return *j;
}

double as_number(const json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "expected a finite number");
  return v;
}
long long as_integer(const json& j, const std::string& path, long long lo, long long hi) {
  if (!j.is_number_integer()) fail(path, "expected an integer");
  const std::string range = "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  if (j.is_number_unsigned()) {
    const unsigned long long u = j.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(hi)) fail(path, range + ", got " + std::to_string(u));
    return static_cast<long long>(u);
  }
  const long long v = j.get<long long>();
  if (v < lo || v > hi) fail(path, range + ", got " + std::to_string(v));
  return v;
}
std::string as_string(const json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "expected a string");
  return j.get<std::string>();
}
bool as_bool(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, "expected true or false");
  return j.get<bool>();
}

double number_or(const json& obj, std::string_view key, const std::string& path, double fallback) {
  const json* j = find(obj, key);
  return j ? as_number(*j, at(path, key)) : fallback;
}
double number(const json& obj, std::string_view key, const std::string& path) {
  return as_number(required(obj, key, path), at(path, key));
}
int int_or(const json& obj, std::string_view key, const std::string& path, int fallback,
           int lo = std::numeric_limits<int>::min(), int hi = std::numeric_limits<int>::max()) {
  const json* j = find(obj, key);
  return j ? static_cast<int>(as_integer(*j, at(path, key), lo, hi)) : fallback;
}
bool bool_or(const json& obj, std::string_view key, const std::string& path, bool fallback) {
  const json* j = find(obj, key);
  return j ? as_bool(*j, at(path, key)) : fallback;
}
void check(bool ok, const std::string& path, const std::string& message) {
  if (!ok) fail(path, message);
}

model::Side read_side(const json& obj, const std::string& path) {
  const std::string s = as_string(required(obj, "side", path), at(path, "side"));
  if (s != "l" && s != "r") fail(at(path, "side"), "expected \"l\" or \"r\", got \"" + s + "\"");
  return s == "l" ? model::Side::Left : model::Side::Right;
}

model::PlayerRef read_ref(const json& j, const std::string& path) {
  object(j, path);
  const model::Side side = read_side(j, path);
  const int unum = static_cast<int>(as_integer(required(j, "unum", path), at(path, "unum"), 1, 11));
  return {side, unum};
}

std::optional<model::Vec2> read_xy(const json& obj, std::string_view kx, std::string_view ky,
                                   const std::string& path) {
  const json* x = find(obj, kx);
  const json* y = find(obj, ky);
  if (!x && !y) return std::nullopt;
  if (!x) fail(at(path, kx), "missing (" + std::string(ky) + " is given)");
  if (!y) fail(at(path, ky), "missing (" + std::string(kx) + " is given)");
  return model::Vec2(as_number(*x, at(path, kx)), as_number(*y, at(path, ky)));
}

model::Player read_player(const json& j, const std::string& path) {
  object(j, path);
  const model::PlayerRef ref = read_ref(j, path);
  model::Player p = model::WorldState::empty_slots()[model::WorldState::slot_index(ref.side, ref.unum)];
  p.type_id = int_or(j, "type", path, 0, 0, 1000);
  p.state = static_cast<uint32_t>(
      as_integer(find(j, "state") ? j["state"] : json(model::player_state::kStand),
                 at(path, "state"), 0, std::numeric_limits<uint32_t>::max()));
  p.position = model::Vec2(number(j, "x", path), number(j, "y", path));
  p.velocity = model::Vec2(number_or(j, "vx", path, 0), number_or(j, "vy", path, 0));
  p.body_deg = number_or(j, "body", path, 0);
  p.neck_deg = number_or(j, "neck", path, 0);
  p.view_width_deg = number_or(j, "view_width", path, p.view_width_deg);
  check(p.view_width_deg >= 0 && p.view_width_deg <= 360, at(path, "view_width"),
        "expected 0..360 degrees");
  p.view_high = bool_or(j, "view_high", path, p.view_high);
  p.stamina = number_or(j, "stamina", path, p.stamina);
  p.effort = number_or(j, "effort", path, p.effort);
  p.recovery = number_or(j, "recovery", path, p.recovery);
  p.stamina_capacity = number_or(j, "stamina_capacity", path, p.stamina_capacity);
  p.focus_dist = number_or(j, "focus_dist", path, p.focus_dist);
  p.focus_dir_deg = number_or(j, "focus_dir", path, p.focus_dir_deg);
  if (const json* pt = find(j, "point_to")) {
    const std::string pp = at(path, "point_to");
    array(*pt, pp);
    check(pt->size() == 2, pp, "expected [x, y]");
    p.point_to = model::Vec2(as_number((*pt)[0], at(pp, 0)), as_number((*pt)[1], at(pp, 1)));
  }
  if (const json* a = find(j, "attention_to")) p.attention_to = read_ref(*a, at(path, "attention_to"));
  if (const json* c = find(j, "counters")) {
    const std::string cp = at(path, "counters");
    array(*c, cp);
    check(c->size() == p.counters.size(), cp,
          "expected " + std::to_string(p.counters.size()) + " counters");
    for (std::size_t i = 0; i < p.counters.size(); ++i)
      p.counters[i] = static_cast<int>(as_integer((*c)[i], at(cp, i), 0, std::numeric_limits<int>::max()));
  }
  return p;
}

model::Team read_team(const json& j, const std::string& path) {
  object(j, path);
  model::Team t;
  if (const json* n = find(j, "name")) t.name = as_string(*n, at(path, "name"));
  t.score = int_or(j, "score", path, 0, 0, 100000);
  if (const json* pen = find(j, "penalties")) {
    const std::string pp = at(path, "penalties");
    object(*pen, pp);
    t.penalties = model::PenaltyScore{int_or(*pen, "scored", pp, 0, 0, 1000),
                                      int_or(*pen, "missed", pp, 0, 0, 1000)};
  }
  return t;
}

model::PlayMode read_play_mode(const json& j, const std::string& path) {
  const std::string name = as_string(j, path);
  if (name.empty()) return model::PlayMode::Null;
  const auto mode = model::play_mode_from_name(name);
  if (!mode) fail(path, "unknown play mode \"" + name + "\"");
  return *mode;
}

model::WorldState read_world(const json& j, const std::string& path) {
  object(j, path);
  model::WorldState w;
  w.cycle = int_or(j, "cycle", path, 0, 0, std::numeric_limits<int>::max());
  if (const json* pm = find(j, "play_mode")) w.play_mode = read_play_mode(*pm, at(path, "play_mode"));
  if (const json* teams = find(j, "teams")) {
    const std::string tp = at(path, "teams");
    array(*teams, tp);
    check(teams->size() == 2, tp, "expected two teams (left, right)");
    for (std::size_t i = 0; i < 2; ++i) w.teams[i] = read_team((*teams)[i], at(tp, i));
  }
  const std::string bp = at(path, "ball");
  const json& ball = object(required(j, "ball", path), bp);
  w.ball.position = model::Vec2(number(ball, "x", bp), number(ball, "y", bp));
  w.ball.velocity = model::Vec2(number_or(ball, "vx", bp, 0), number_or(ball, "vy", bp, 0));
  const std::string pp = at(path, "players");
  const json& players = array(required(j, "players", path), pp);
  std::array<bool, 2 * model::kMaxPlayersPerSide> seen{};
  for (std::size_t i = 0; i < players.size(); ++i) {
    const model::Player p = read_player(players[i], at(pp, i));
    const int slot = model::WorldState::slot_index(p.side, p.unum);
    check(!seen[slot], at(pp, i),
          std::string("player ") + model::side_char(p.side) + " " + std::to_string(p.unum) +
              " appears twice");
    seen[slot] = true;
    w.players[slot] = p;
  }
  return w;
}

model::FieldGeometry read_field(const json& j, const std::string& path) {
  object(j, path);
  model::FieldGeometry f;
  const auto positive = [&](std::string_view key, double& value) {
    value = number_or(j, key, path, value);
    check(value > 0, at(path, key), "expected a positive number");
  };
  positive("pitch_length", f.pitch_length);
  positive("pitch_width", f.pitch_width);
  f.pitch_margin = number_or(j, "pitch_margin", path, f.pitch_margin);
  positive("goal_width", f.goal_width);
  positive("goal_depth", f.goal_depth);
  positive("penalty_area_length", f.penalty_area_length);
  positive("penalty_area_width", f.penalty_area_width);
  positive("goal_area_length", f.goal_area_length);
  positive("goal_area_width", f.goal_area_width);
  positive("center_circle_radius", f.center_circle_radius);
  positive("corner_arc_radius", f.corner_arc_radius);
  positive("penalty_spot_distance", f.penalty_spot_distance);
  positive("ball_size", f.ball_size);
  return f;
}

model::PlayerType read_player_type(const json& j, const std::string& path, int index) {
  object(j, path);
  model::PlayerType t;
  t.id = int_or(j, "id", path, index, index, index);
  const auto num = [&](std::string_view key, double& value) { value = number_or(j, key, path, value); };
  num("player_speed_max", t.player_speed_max);
  num("stamina_inc_max", t.stamina_inc_max);
  num("player_decay", t.player_decay);
  num("inertia_moment", t.inertia_moment);
  num("dash_power_rate", t.dash_power_rate);
  num("player_size", t.player_size);
  num("kickable_margin", t.kickable_margin);
  num("kick_rand", t.kick_rand);
  num("extra_stamina", t.extra_stamina);
  num("effort_max", t.effort_max);
  num("effort_min", t.effort_min);
  num("kick_power_rate", t.kick_power_rate);
  num("foul_detect_probability", t.foul_detect_probability);
  num("catchable_area_l_stretch", t.catchable_area_l_stretch);
  return t;
}

model::ModelParams read_params(const json& j, const std::string& path) {
  object(j, path);
  model::ModelParams p;
  p.shoot_threshold = number_or(j, "shoot_threshold", path, p.shoot_threshold);
  p.d_unit = number_or(j, "d_unit", path, p.d_unit);
  check(p.d_unit > 0, at(path, "d_unit"), "expected a number > 0");
  p.xi_triangle_rule = bool_or(j, "xi_triangle_rule", path, p.xi_triangle_rule);
  p.xi_press_rule = bool_or(j, "xi_press_rule", path, p.xi_press_rule);
  p.press_radius = number_or(j, "press_radius", path, p.press_radius);
  check(p.press_radius >= 0, at(path, "press_radius"), "expected a number >= 0");
  p.trust_threshold = number_or(j, "trust_threshold", path, p.trust_threshold);
  check(p.trust_threshold >= 0, at(path, "trust_threshold"), "expected a number >= 0");
  p.dribble_directions = int_or(j, "dribble_directions", path, p.dribble_directions, 0, 360);
  p.dribble_radius = number_or(j, "dribble_radius", path, p.dribble_radius);
  check(p.dribble_radius >= 0, at(path, "dribble_radius"), "expected a number >= 0");
  p.gradient_step = number_or(j, "gradient_step", path, p.gradient_step);
  if (const json* k = find(j, "kick_override")) {
    const std::string kp = at(path, "kick_override");
    object(*k, kp);
    p.kick_override = model::KickAbility{number(*k, "f", kp), number(*k, "f_max", kp)};
    check(p.kick_override->f_max > 0, at(kp, "f_max"), "expected a number > 0");
    check(p.kick_override->f >= 0, at(kp, "f"), "expected a number >= 0");
  }
  return p;
}

model::WhatIfLayer read_what_if(const json& j, const std::string& path) {
  object(j, path);
  model::WhatIfLayer w;
  if (const json* ball = find(j, "ball")) {
    const std::string bp = at(path, "ball");
    object(*ball, bp);
    w.ball.position = read_xy(*ball, "x", "y", bp);
    w.ball.velocity = read_xy(*ball, "vx", "vy", bp);
  }
  const auto list = [&](std::string_view key) -> const json* {
    const json* l = find(j, key);
    if (l) array(*l, at(path, key));
    return l;
  };
  if (const json* players = list("players")) {
    const std::string pp = at(path, "players");
    for (std::size_t i = 0; i < players->size(); ++i) {
      const std::string ip = at(pp, i);
      const json& e = (*players)[i];
      model::PlayerEdit edit{read_ref(e, ip), read_xy(e, "x", "y", ip), std::nullopt};
      if (const json* b = find(e, "body")) edit.body_deg = as_number(*b, at(ip, "body"));
      for (const model::PlayerEdit& other : w.players)
        check(!(other.player == edit.player), ip, "player edited twice");
      w.players.push_back(edit);
    }
  }
  if (const json* added = list("added")) {
    for (std::size_t i = 0; i < added->size(); ++i) {
      model::Player p = read_player((*added)[i], at(at(path, "added"), i));
      for (const model::Player& other : w.added)
        check(other.ref() != p.ref(), at(at(path, "added"), i), "player added twice");
      w.added.push_back(p);
    }
  }
  if (const json* removed = list("removed"))
    for (std::size_t i = 0; i < removed->size(); ++i)
      w.removed.push_back(read_ref((*removed)[i], at(at(path, "removed"), i)));
  return w;
}

SceneSource read_source(const json& j, const std::string& path) {
  object(j, path);
  SceneSource s;
  s.kind = as_string(required(j, "kind", path), at(path, "kind"));
  if (s.kind != "log" && s.kind != "sandbox" && s.kind != "sample")
    fail(at(path, "kind"), "expected \"log\", \"sandbox\" or \"sample\", got \"" + s.kind + "\"");
  if (const json* l = find(j, "log")) s.log_path = as_string(*l, at(path, "log"));
  s.cycle = int_or(j, "cycle", path, 0, 0, std::numeric_limits<int>::max());
  s.sub_step = int_or(j, "sub_step", path, 0, 0, std::numeric_limits<int>::max());
  return s;
}

std::string read_formation(const json& obj, std::string_view key, const std::string& path) {
  const json* j = find(obj, key);
  if (!j) return "4-4-2";
  const std::string name = as_string(*j, at(path, key));
  const auto formation = embedded_formation(name);
  if (!formation) fail(at(path, key), formation.error());
  return name;
}

Scene read_scene(const json& j) {
  object(j, "(top level)");
  const int version = static_cast<int>(
      as_integer(required(j, "fieldlens_scene", ""), "fieldlens_scene", 1, 1000000));
  if (version > kSceneVersion)
    fail("fieldlens_scene", "version " + std::to_string(version) + " is newer than this fieldlens (" +
                                std::to_string(kSceneVersion) + ")");
  Scene s;
  if (const json* src = find(j, "source")) s.source = read_source(*src, "source");
  s.world = read_world(required(j, "world", ""), "world");
  if (const json* f = find(j, "field")) s.field = read_field(*f, "field");
  if (const json* types = find(j, "player_types")) {
    array(*types, "player_types");
    check(types->size() <= 1000, "player_types", "too many types");
    for (std::size_t i = 0; i < types->size(); ++i)
      s.player_types.push_back(read_player_type((*types)[i], at("player_types", i), static_cast<int>(i)));
  }
  if (const json* w = find(j, "what_if")) s.what_if = read_what_if(*w, "what_if");
  if (const json* p = find(j, "params")) s.params = read_params(*p, "params");
  if (const json* f = find(j, "formations")) {
    object(*f, "formations");
    s.formation_l = read_formation(*f, "l", "formations");
    s.formation_r = read_formation(*f, "r", "formations");
  }
  if (const json* sel = find(j, "selection")) {
    if (sel->is_string()) {
      check(sel->get<std::string>() == "ball", "selection", "expected \"ball\", {side, unum} or null");
      s.selection = model::ObjectRef::ball();
    } else {
      s.selection = model::ObjectRef::of(read_ref(*sel, "selection"));
    }
  }
  if (const json* e = find(j, "expect")) s.expect = *e;
  return s;
}

}  // namespace

json scene_to_json(const Scene& s) {
  json source = {{"kind", s.source.kind}};
  if (!s.source.log_path.empty()) source["log"] = s.source.log_path;
  if (s.source.kind != "sandbox") {
    source["cycle"] = s.source.cycle;
    source["sub_step"] = s.source.sub_step;
  }
  json types = json::array();
  for (const model::PlayerType& t : s.player_types) types.push_back(player_type_json(t));
  json out = {{"fieldlens_scene", kSceneVersion},
              {"source", std::move(source)},
              {"world", world_json(s.world)},
              {"field", field_json(s.field)},
              {"player_types", std::move(types)},
              {"what_if", what_if_json(s.what_if)},
              {"params", params_json(s.params)},
              {"formations", {{"l", s.formation_l}, {"r", s.formation_r}}}};
  if (!s.selection)
    out["selection"] = nullptr;
  else if (s.selection->is_ball)
    out["selection"] = "ball";
  else
    out["selection"] = player_ref_json(s.selection->player);
  if (!s.expect.is_null()) out["expect"] = s.expect;
  return out;
}

// A team name from a log need not be UTF-8: json_dump writes U+FFFD where dump() would throw.
std::string scene_to_text(const Scene& scene) { return text::json_dump(scene_to_json(scene), 2) + "\n"; }

model::Result<Scene> scene_from_text(std::string_view text, std::string_view source_name) {
  const std::string name(source_name);
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    return model::Error{name + ": not JSON: " + e.what()};
  }
  try {
    return read_scene(j);
  } catch (const SceneError& e) {
    return model::Error{name + ": " + e.path + ": " + e.message};
  } catch (const std::exception& e) {
    return model::Error{name + ": " + e.what()};
  }
}

model::Result<Scene> load_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return model::Error{path + ": cannot open the scene file"};
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) return model::Error{path + ": read error"};
  return scene_from_text(text.str(), path);
}

std::string save_scene_file(const Scene& scene, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return path + ": cannot write the scene file";
  out << scene_to_text(scene);
  out.close();
  if (!out) return path + ": write error";
  return {};
}

Scene sandbox_scene(const std::string& formation_l, const std::string& formation_r) {
  Scene s;
  s.source.kind = "sandbox";
  s.formation_l = formation_l;
  s.formation_r = formation_r;
  const auto fl = embedded_formation(formation_l);
  const auto fr = embedded_formation(formation_r);
  if (fl && fr) s.world = model::kickoff_world(*fl, *fr, s.field);
  return s;
}

}  // namespace fieldlens::scene
