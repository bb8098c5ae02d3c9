#include "model/shots.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/kick_ability.h"
#include "model/possession.h"
#include "model/visual_angle.h"

namespace model {

namespace {

constexpr uint32_t kTouchBits = player_state::kKick | player_state::kCatch | player_state::kTackle;

// The touches that reached the ball: a failed kick, catch or tackle sets its fault bit too
// (a goalie's catch that missed leaves the ball on its way into the goal).
uint32_t touch_bits(uint32_t state) {
  uint32_t bits = state & kTouchBits;
  if (state & player_state::kKickFault) bits &= ~player_state::kKick;
  if (state & player_state::kCatchFault) bits &= ~player_state::kCatch;
  if (state & player_state::kTackleFault) bits &= ~player_state::kTackle;
  return bits;
}

double angle_of(const Vec2& from, const Vec2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

// `a` relative to `centre`, in (-pi, pi].
double relative_angle(double a, double centre) { return std::remainder(a - centre, 2 * std::numbers::pi); }

const Player* opposing_goalie(const WorldState& world, Side shooter_side) {
  for (const Player& p : world.side_players(opponent(shooter_side)))
    if (p.on_pitch() && p.is_goalie()) return &p;
  return nullptr;
}

bool scored_by(PlayMode mode, Side side) {
  return mode == (side == Side::Left ? PlayMode::AfterGoal_Left : PlayMode::AfterGoal_Right);
}

}  // namespace

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

std::string_view outcome_name(ShotOutcome outcome) {
  switch (outcome) {
    case ShotOutcome::Goal: return "goal";
    case ShotOutcome::Saved: return "saved";
    case ShotOutcome::Blocked: return "blocked";
    case ShotOutcome::Missed: return "missed";
  }
  return "missed";
}

ShotContext shot_context_from(const ParamSet& server, const PlayerTypes& types, const ModelParams& params) {
  ShotContext c;
  c.field = field_geometry_from(server);
  c.types = types;
  c.params = params;
  c.ball_decay = server.get("ball_decay", c.ball_decay);
  c.ball_rand = server.get("ball_rand", c.ball_rand);
  c.goalie_reach = server.get("catchable_area_l", c.goalie_reach);
  return c;
}

std::optional<Vec2> goal_line_crossing(const Ball& ball, double goal_x, double half_width, double ball_decay) {
  const Vec2 p = ball.position, v = ball.velocity;
  if (!p.allFinite() || !v.allFinite() || v.x() == 0) return std::nullopt;
  const double to_line = goal_x - p.x();
  if (to_line * v.x() < 0) return std::nullopt;  // moving away from that line
  const Vec2 crossing = p + (to_line / v.x()) * v;
  if (std::abs(crossing.y()) > half_width) return std::nullopt;
  if (!(ball_decay > 0 && ball_decay < 1)) ball_decay = 0.94;
  if ((crossing - p).norm() > v.norm() / (1 - ball_decay)) return std::nullopt;  // stops short
  return crossing;
}

double open_angle(const Vec2& point, const Vec2& goalie, double reach, const GoalPosts& posts) {
  const double alpha = visual_angle(point, posts);
  const double dist = (goalie - point).norm();
  if (alpha <= 0) return 0;
  if (dist <= reach) return 0;  // the goalie is on the ball
  // The mouth as an interval of directions around its first post, and the goalie's shadow.
  const double a1 = angle_of(point, posts.first);
  double lo = 0, hi = relative_angle(angle_of(point, posts.second), a1);
  if (hi < lo) std::swap(lo, hi);
  const double g = relative_angle(angle_of(point, goalie), a1);
  const double half = std::asin(std::min(1.0, reach / dist));
  const double covered = std::max(0.0, std::min(hi, g + half) - std::max(lo, g - half));
  return std::max(0.0, alpha - covered);
}

ShotFinder::ShotFinder(ShotContext context) : context_(std::move(context)) {}

std::vector<Kick> ShotFinder::touches_at(const WorldState& world, std::size_t index) const {
  std::vector<Kick> touches;
  const bool repeat = previous_ && previous_->cycle == world.cycle;  // a stoppage's repeated show
  for (const Player& p : world.players) {
    uint32_t bits = touch_bits(p.state);
    if (!p.on_pitch() || bits == 0) continue;
    if (previous_) {
      // A stoppage repeats its cycle's bits; a tackle's bit stays up while the tackler is
      // frozen (tackle_cycles), so only its first show is the touch.
      const uint32_t before = touch_bits(previous_->player(p.side, p.unum).state);
      bits &= ~(repeat ? before : (before & player_state::kTackle));
      if (bits == 0) continue;
    }
    touches.push_back({index, world.cycle, p.ref(), false});
  }
  if (touches.empty() && previous_ && !repeat && world.play_mode == PlayMode::PlayOn &&
      previous_->play_mode == PlayMode::PlayOn) {
    // No bit: a velocity change beyond the noise (ball_rand of the speed per component)
    // while someone had the ball within reach counts as that player's kick.
    const Vec2 expected = context_.ball_decay * previous_->ball.velocity;
    const double noise = 0.1 + 2 * context_.ball_rand * previous_->ball.velocity.norm();
    bool collided = false;
    for (const Player& p : world.players) collided |= (p.state & player_state::kBallCollide) != 0;
    if (!collided && (world.ball.velocity - expected).norm() > noise) {
      const Player* nearest = nullptr;
      double best = 0;
      for (const Player& p : previous_->players) {
        if (!p.on_pitch()) continue;
        const PlayerType& t = player_type_of(p.type_id, context_.types);
        const double reach = t.player_size + context_.field.ball_size + t.kickable_margin;
        const double dist = (p.position - previous_->ball.position).norm();
        if (dist <= reach && (!nearest || dist < best)) nearest = &p, best = dist;
      }
      if (nearest) touches.push_back({index, world.cycle, nearest->ref(), true});
    }
  }
  return touches;
}

std::optional<Shot> ShotFinder::shot_of(const Kick& kick, const WorldState& world) const {
  const Side side = kick.kicker.side;
  const double goal_x = attacked_goal_x(context_.field, side);
  const auto crossing = goal_line_crossing(world.ball, goal_x, context_.field.goal_width / 2 + context_.post_margin,
                                           context_.ball_decay);
  if (!crossing) return std::nullopt;
  const Player& shooter = world.player(side, kick.kicker.unum);
  Shot s;
  s.kick = kick;
  s.position = shooter.position;
  s.crossing = *crossing;
  s.goal_line_m = std::abs(goal_x - s.position.x());
  s.goal_distance_m = (Vec2(goal_x, 0) - s.position).norm();
  const std::vector<Vec2> opponents = on_pitch_positions(world, opponent(side));
  s.eval = evaluate_shot(s.position, side, kick_ability(shooter.type_id, context_.types, context_.params), opponents,
                         context_.field, context_.params);
  if (const Player* g = opposing_goalie(world, side)) {
    s.goalie.present = true;
    s.goalie.to_shot_line = distance_to_segment(g->position, s.position, s.crossing);
    s.goalie.to_shooter = (g->position - s.position).norm();
    s.goalie.open_angle =
        open_angle(s.position, g->position, context_.goalie_reach, goal_posts(context_.field, goal_x));
  } else {
    s.goalie.to_shot_line = s.goalie.to_shooter = (Vec2(goal_x, 0) - s.position).norm();
    s.goalie.open_angle = s.eval.alpha;
  }
  return s;
}

void ShotFinder::follow_open_shot(const WorldState& world, const std::vector<Kick>& touches) {
  Shot& s = *open_;
  const auto close = [&](ShotOutcome outcome) {
    s.outcome = outcome;
    s.outcome_cycle = world.cycle;
    shots_.push_back(s);
    open_.reset();
  };
  if (scored_by(world.play_mode, s.kick.kicker.side)) return close(ShotOutcome::Goal);
  for (const Kick& t : touches) {
    if (t.kicker == s.kick.kicker) {  // his own next touch: that kick was a dribble
      if (t.show_index == s.kick.show_index) continue;
      open_.reset();
      return;
    }
    const Player& p = world.player(t.kicker.side, t.kicker.unum);
    return close(p.side != s.kick.kicker.side && p.is_goalie() ? ShotOutcome::Saved : ShotOutcome::Blocked);
  }
  if ((is_dead_ball(world.play_mode) && world.play_mode != open_mode_) || world.ball.velocity.norm() < 0.01 ||
      ++open_age_ > context_.horizon)
    return close(ShotOutcome::Missed);
}

void ShotFinder::add(WorldState world, std::size_t index) {
  const std::vector<Kick> touches = touches_at(world, index);
  if (open_) follow_open_shot(world, touches);
  for (const Kick& t : touches) {
    const Player& p = world.player(t.kicker.side, t.kicker.unum);
    // A tackle moves the ball as a kick does; a catch holds it.
    if (!t.by_velocity && (touch_bits(p.state) & (player_state::kKick | player_state::kTackle)) == 0) continue;
    kicks_.push_back(t);
    if (open_) continue;  // two kicks in one show: the first shot stays open
    if (auto shot = shot_of(t, world)) {
      open_ = std::move(shot);
      open_mode_ = world.play_mode;
      open_age_ = 0;
    }
  }
  previous_ = std::move(world);
}

std::vector<Shot> ShotFinder::finish() {
  if (open_) {
    open_->outcome = ShotOutcome::Missed;
    open_->outcome_cycle = previous_ ? previous_->cycle : open_->kick.cycle;
    shots_.push_back(*open_);
    open_.reset();
  }
  return std::move(shots_);
}

std::vector<Shot> find_shots(const std::vector<WorldState>& shows, const ShotContext& context) {
  ShotFinder finder(context);
  for (std::size_t i = 0; i < shows.size(); ++i) finder.add(shows[i], i);
  return finder.finish();
}

}  // namespace model
