#include "app/cli/bench_model.h"

#include <random>

#include "app/cli/bench_registry.h"
#include "model/shooting_grid.h"
#include "model/world_decisions.h"

namespace fieldlens::cli::bench_model {
namespace {

using namespace model;

// The same scene as tests/benchmarks/model_grid_benchmark.cpp.
ShooterContext eleven_opponents() {
  std::mt19937 rng(2004);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  ShooterContext ctx;
  ctx.kick = {0.024, 0.027};
  for (int i = 0; i < 11; ++i) ctx.opponents.emplace_back(x(rng), y(rng));
  return ctx;
}

// A 5 x 5 formation whose homes are its zone centres, built in code (no asset needed).
Formation grid_formation() {
  Formation f;
  f.name = "bench";
  f.columns = 5;
  f.rows = 5;
  for (int unum = 1; unum <= 11; ++unum) {
    FormationRole& r = f.roles[unum - 1];
    r.unum = unum;
    r.zone = {unum == 1 ? 0 : 1 + (unum - 2) / 4, unum == 1 ? 2 : (unum - 2) % 4 + (unum > 9)};
    r.home = Vec2(-52.5 + (r.zone.column + 0.5) * 21, -34 + (r.zone.row + 0.5) * 13.6);
  }
  return f;
}

}  // namespace

double grid_s() {
  const FieldGeometry field;
  ShootingGrid grid(pitch_grid(field, 1050, 680));
  const ShooterContext ctx = eleven_opponents();
  return median_ms(21, [&] { grid.evaluate_shooting(field, ctx); });
}

double grid_scalar() {
  const FieldGeometry field;
  const GridSpec spec = pitch_grid(field, 1050, 680);
  const ShooterContext ctx = eleven_opponents();
  ReferenceGrid out;
  return median_ms(5, [&] { shooting_grid_reference(spec, field, ctx, out); });
}

double grid_d() {
  const FieldGeometry field;
  ShootingGrid grid(pitch_grid(field, 1050, 680));
  return median_ms(21, [&] { grid.evaluate_defensive(field, Side::Left, 1.0); });
}

double decide_all() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  WorldState world;
  world.play_mode = PlayMode::PlayOn;
  for (Player& p : world.players) {
    p.state = player_state::kStand;
    p.position = Vec2(x(rng), y(rng));
  }
  world.ball.position = world.players[9].position + Vec2(0.3, 0);
  const FieldGeometry field;
  const std::array<Formation, 2> formations = {grid_formation(), grid_formation()};
  const ModelParams params;
  volatile std::size_t sink = 0;
  return median_ms(101, [&] {
    sink = sink + model::decide_all(world, field, {}, formations, params).players.size();
  });
}

}  // namespace fieldlens::cli::bench_model
