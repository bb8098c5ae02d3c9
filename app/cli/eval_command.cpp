// `fieldlens eval`: the paper's functions at one point, as JSON or a short table.
#include "app/cli/eval_command.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "model/evaluation.h"
#include "model/interference.h"
#include "model/visual_angle.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

constexpr CommandErrors kEval{"eval"};

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

std::optional<double> parse_number(std::string_view text) {
  const std::string t = trim(text);
  double value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

// "x,y;x,y;...": empty items (a trailing ';') are skipped.
std::optional<std::vector<model::Vec2>> parse_opponents(const std::string& text,
                                                        std::string& error) {
  std::vector<model::Vec2> out;
  std::size_t start = 0;
  int item = 0;
  while (start <= text.size()) {
    const std::size_t stop = std::min(text.find(';', start), text.size());
    const std::string part = trim(std::string_view(text).substr(start, stop - start));
    start = stop + 1;
    ++item;
    if (part.empty()) continue;
    const std::size_t comma = part.find(',');
    const auto x = comma == std::string::npos ? std::nullopt : parse_number(part.substr(0, comma));
    const auto y = comma == std::string::npos ? std::nullopt : parse_number(part.substr(comma + 1));
    if (!x || !y) {
      error = "--opponents: item " + std::to_string(item) + " '" + part +
              "' is not x,y with finite numbers";
      return std::nullopt;
    }
    out.emplace_back(*x, *y);
  }
  return out;
}


// What is wrong with the numbers, or nothing.
std::optional<std::string> usage_problem(const EvalOptions& o) {
  if (!std::isfinite(o.x) || !std::isfinite(o.y)) return "--x and --y must be finite";
  if (!(o.side.size() == 1 && model::side_from_char(o.side[0]))) return "--side must be l or r, not '" + o.side + "'";
  if (!std::isfinite(o.f) || !std::isfinite(o.f_max) || o.f < 0 || o.f_max <= 0)
    return "--f must be >= 0 and --fmax > 0 (finite)";
  if (o.f > o.f_max) return "--f must not exceed --fmax";
  if (!std::isfinite(o.d_unit) || o.d_unit <= 0) return "--d-unit must be > 0";
  if (!std::isfinite(o.press_radius) || o.press_radius < 0) return "--press-radius must be >= 0";
  if (o.xi && *o.xi < 0) return "--xi must be >= 0";
  return std::nullopt;
}

// The model's numbers at the point, for the side's attacked and own goals.
struct PointEvaluation {
  model::Side side = model::Side::Left;
  std::optional<model::Interference> interference;  // with --opponents
  int xi = 0;
  double goal_x = 0, d = 0, alpha = 0, s = 0;
  double own_x = 0, own_d = 0, own_alpha = 0, defensive = 0;
  model::Vec2 grad = model::Vec2::Zero();
  Eigen::Vector2d pair = Eigen::Vector2d::Zero();
};

PointEvaluation evaluate(const EvalOptions& o, model::Side side, std::optional<model::Interference> interference) {
  const model::FieldGeometry field;
  const model::Vec2 point(o.x, o.y);
  PointEvaluation e;
  e.side = side;
  e.interference = std::move(interference);
  e.xi = e.interference ? e.interference->xi() : o.xi.value_or(0);
  e.goal_x = model::attacked_goal_x(field, side);
  e.d = model::goal_line_distance(o.x, e.goal_x, o.d_unit);
  e.alpha = model::visual_angle(point, model::goal_posts(field, e.goal_x));
  e.s = model::shooting_success(e.d, e.alpha, o.f, o.f_max, e.xi);
  e.own_x = model::own_goal_x(field, side);
  e.own_d = model::goal_line_distance(o.x, e.own_x, o.d_unit);
  e.own_alpha = model::visual_angle(point, model::goal_posts(field, e.own_x));
  e.defensive = model::defensive(e.own_d, e.own_alpha);
  e.grad = model::field_gradient(point, field, e.own_x, o.d_unit);
  e.pair = model::paper_gradient(e.own_d, e.own_alpha);
  return e;
}

nlohmann::json to_json(const EvalOptions& o, const PointEvaluation& e) {
  nlohmann::json result = {
      {"x", o.x},
      {"y", o.y},
      {"side", std::string(1, model::side_char(e.side))},
      {"goal_x", e.goal_x},
      {"d", e.d},
      {"alpha", e.alpha},
      {"xi", e.xi},
      {"f", o.f},
      {"fmax", o.f_max},
      {"shooting_success", e.s},
      {"own_goal_x", e.own_x},
      {"defensive_d", e.own_d},
      {"defensive_alpha", e.own_alpha},
      {"defensive", e.defensive},
      {"field_gradient", {e.grad.x(), e.grad.y()}},
      {"paper_gradient", {e.pair.x(), e.pair.y()}},
      {"d_unit", o.d_unit},
      {"press_radius", o.press_radius},
  };
  if (e.interference) {
    result["xi_in_triangle"] = e.interference->in_triangle;
    result["xi_pressing"] = e.interference->pressing;
  }
  return result;
}

void print_text(std::ostream& out, const EvalOptions& o, const PointEvaluation& e) {
  print(out, "point            (%g, %g), side %c attacks the goal at x = %g\n", o.x, o.y, model::side_char(e.side),
        e.goal_x);
  print(out, "d                %.6g (d_unit %g m)\n", e.d, o.d_unit);
  print(out, "alpha            %.6g rad (%.4g deg)\n", e.alpha, e.alpha * 180 / M_PI);
  if (e.interference)
    print(out, "xi               %d (%d in the shot triangle, %d within %g m)\n", e.xi, e.interference->in_triangle,
          e.interference->pressing, o.press_radius);
  else
    print(out, "xi               %d\n", e.xi);
  print(out, "f / f_max        %g / %g\n", o.f, o.f_max);
  print(out, "Shooting_Success %.6g\n", e.s);
  print(out, "own goal         x = %g: d %.6g, alpha %.6g\n", e.own_x, e.own_d, e.own_alpha);
  print(out, "Defensive        %.6g\n", e.defensive);
  print(out, "grad D (field)   (%.6g, %.6g) per metre\n", e.grad.x(), e.grad.y());
  print(out, "grad D (paper)   dD/dd %.6g, dD/dalpha %.6g\n", e.pair.x(), e.pair.y());
}

}  // namespace

int run_eval(const EvalOptions& o, std::ostream& out, std::ostream& err) {
  if (const auto problem = usage_problem(o)) return kEval.bad_usage(err, *problem);
  const model::Side side = *model::side_from_char(o.side[0]);
  std::optional<model::Interference> interference;
  if (o.opponents) {
    std::string error;
    const auto opponents = parse_opponents(*o.opponents, error);
    if (!opponents) return kEval.bad_usage(err, error);
    model::ModelParams params;
    params.d_unit = o.d_unit;
    params.press_radius = o.press_radius;
    const model::FieldGeometry field;
    interference = model::interference(model::Vec2(o.x, o.y),
                                       model::goal_posts(field, model::attacked_goal_x(field, side)), *opponents, params);
  }
  const PointEvaluation e = evaluate(o, side, std::move(interference));
  if (o.json) {
    out << text::json_dump(to_json(o, e)) << "\n";
    out.flush();
  } else {
    print_text(out, o, e);
  }
  return kExitOk;
}

void add_eval_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* cmd = root.add_subcommand(
      "eval", "Evaluate Shooting_Success, Defensive and its gradients at one point");
  cmd->add_option("--x", options->x, "Point x (m, field frame)")->required();
  cmd->add_option("--y", options->y, "Point y (m, field frame, y down)")->required();
  cmd->add_option("--side", options->side, "Attacking side: l attacks x = +52.5, r x = -52.5")
      ->default_str("l");
  cmd->add_option("--f", options->f, "Kicking ability f (default 1)");
  cmd->add_option("--fmax", options->f_max, "Best kicking ability of the game f_max (default 1)");
  CLI::Option* xi = cmd->add_option("--xi", options->xi, "Interference xi, given directly (>= 0)");
  CLI::Option* opp = cmd->add_option("--opponents", options->opponents,
                                     "Opponents \"x,y;x,y;...\": xi by the triangle and press rules");
  xi->excludes(opp);
  opp->excludes(xi);
  cmd->add_option("--d-unit", options->d_unit, "Metres per unit of d (default 1)");
  cmd->add_option("--press-radius", options->press_radius,
                  "Press radius of the xi rule in m (default 2)");
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->callback([&run, options] { run = [options] { return run_eval(*options, std::cout, std::cerr); }; });
}

}  // namespace fieldlens::cli
