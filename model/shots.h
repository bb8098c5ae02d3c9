#pragma once
// Kicks and shots found in a game's sequence of world states (issue 16), with the model's
// numbers at the kick and the shot's outcome. Pure: the caller feeds the shows in order.
//
// A kick: a player's kick bit (once per cycle: a stoppage's repeated shows do not repeat
// it), a successful tackle's first show, or, in play_on, the ball's velocity changing beyond the server's noise while a
// player had it within its kickable area. A kick is a shot when the ball's course after
// it (the kick's show: rcssserver writes the show after the kick moved the ball) crosses
// the goal line its side attacks within `post_margin` outside the posts before it stops.
// The outcome: goal (the kicker's side's goal_X play mode comes first), saved (the
// opposing goalie kicks, catches or tackles first), blocked (another player does),
// missed (a dead ball, the ball stopped, or nothing within `horizon` shows). A kick the
// kicker follows with his own next touch is a dribble, not a shot, and is dropped.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "model/field_geometry.h"
#include "model/model_params.h"
#include "model/player_type.h"
#include "model/server_params.h"
#include "model/shot_evaluation.h"
#include "model/world_state.h"

namespace model {

struct ShotContext {
  FieldGeometry field;
  PlayerTypes types;
  ModelParams params;             // d_unit, xi rules, f override
  double ball_decay = 0.94;       // server::ball_decay
  double ball_rand = 0.05;        // server::ball_rand (the velocity noise a kick test allows)
  double goalie_reach = 1.2;      // server::catchable_area_l: the goalie's cover, metres
  double post_margin = 1.0;       // metres outside each post that still count as on target
  int horizon = 200;              // shows after the kick before an open shot counts as missed
};

// The server's ball_decay, ball_rand and catchable_area_l and the field from `server`.
ShotContext shot_context_from(const ParamSet& server, const PlayerTypes& types, const ModelParams& params);

struct Kick {
  std::size_t show_index = 0;
  int cycle = 0;
  PlayerRef kicker;
  bool by_velocity = false;  // found by the velocity change, no kick bit
  bool operator==(const Kick&) const = default;
};

enum class ShotOutcome { Goal, Saved, Blocked, Missed };
std::string_view outcome_name(ShotOutcome outcome);  // "goal", "saved", "blocked", "missed"

// Where the opposing goalie stands against the shot (the xG model's inputs).
struct GoalieView {
  bool present = false;
  double to_shot_line = 0;  // metres from the segment kick point -> goal-line crossing
  double to_shooter = 0;    // metres
  double open_angle = 0;    // radians of the goal mouth the goalie's reach does not cover
};

struct Shot {
  Kick kick;
  Vec2 position = Vec2::Zero();  // the shooter's, at the kick's show
  Vec2 crossing = Vec2::Zero();  // where the ball's course meets the goal line
  double goal_line_m = 0;        // |goal_x - x| in metres (d at d_unit 1)
  double goal_distance_m = 0;    // to the centre of the goal mouth
  ShotEvaluation eval;           // d, alpha, xi, f, f_max, S at the current d_unit
  GoalieView goalie;
  ShotOutcome outcome = ShotOutcome::Missed;
  int outcome_cycle = 0;
};

// Where the course of `ball` crosses the line x = goal_x heading there, if it reaches it
// before stopping (ball_decay per cycle) and crosses within |y| <= half_width.
std::optional<Vec2> goal_line_crossing(const Ball& ball, double goal_x, double half_width, double ball_decay);

// The uncovered part of the goal mouth seen from `point`: alpha less the angular shadow of
// a goalie at `goalie` who covers `reach` metres around himself.
double open_angle(const Vec2& point, const Vec2& goalie, double reach, const GoalPosts& posts);
// The distance from `p` to the segment a-b.
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

class ShotFinder {
 public:
  explicit ShotFinder(ShotContext context);
  // The next show, in timeline order (`index` is its position there). Kept as the previous
  // show afterwards: pass it by move when done with it.
  void add(WorldState world, std::size_t index);
  // Closes a shot still open (missed) and returns every shot, in kick order.
  std::vector<Shot> finish();
  const std::vector<Kick>& kicks() const { return kicks_; }

 private:
  void follow_open_shot(const WorldState& world, const std::vector<Kick>& touches);
  std::vector<Kick> touches_at(const WorldState& world, std::size_t index) const;
  std::optional<Shot> shot_of(const Kick& kick, const WorldState& world) const;

  ShotContext context_;
  std::optional<WorldState> previous_;
  std::vector<Kick> kicks_;
  std::vector<Shot> shots_;
  std::optional<Shot> open_;
  PlayMode open_mode_ = PlayMode::PlayOn;
  int open_age_ = 0;
};

// All shots of a sequence of shows (tests and small tools).
std::vector<Shot> find_shots(const std::vector<WorldState>& shows, const ShotContext& context);

}  // namespace model
