// Shooting_Success over the pitch at 0.1 m (1050 x 680 cells) with 11 opponents: the plain
// scalar double loop (the oracle) against the vectorised ShootingGrid. And pitch control's
// float grid (22 players) at the window's cells, against its double reference.
#include <benchmark/benchmark.h>

#include <random>

#include "model/control_grid.h"
#include "model/shooting_grid.h"

namespace {

using namespace model;

ShooterContext eleven_opponents() {
  std::mt19937 rng(2004);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  ShooterContext ctx;
  ctx.kick = {0.024, 0.027};
  for (int i = 0; i < 11; ++i) ctx.opponents.emplace_back(x(rng), y(rng));
  return ctx;
}

void BM_GridScalarDouble(benchmark::State& state) {
  const FieldGeometry field;
  const GridSpec spec = pitch_grid(field, 1050, 680);
  const ShooterContext ctx = eleven_opponents();
  ReferenceGrid out;  // preallocated by the first call, like the grid's buffers
  for (auto _ : state) {
    shooting_grid_reference(spec, field, ctx, out);
    benchmark::DoNotOptimize(out.shooting.data());
  }
}
BENCHMARK(BM_GridScalarDouble)->Unit(benchmark::kMillisecond);

void BM_GridShooting(benchmark::State& state) {
  const FieldGeometry field;
  ShootingGrid grid(pitch_grid(field, 1050, 680));
  const ShooterContext ctx = eleven_opponents();
  for (auto _ : state) {
    grid.evaluate_shooting(field, ctx);
    benchmark::DoNotOptimize(grid.shooting().data());
  }
}
BENCHMARK(BM_GridShooting)->Unit(benchmark::kMillisecond);

void BM_GridDefensive(benchmark::State& state) {
  const FieldGeometry field;
  ShootingGrid grid(pitch_grid(field, 1050, 680));
  for (auto _ : state) {
    grid.evaluate_defensive(field, Side::Left, 1.0);
    benchmark::DoNotOptimize(grid.defensive().data());
  }
}
BENCHMARK(BM_GridDefensive)->Unit(benchmark::kMillisecond);

// 22 players spread over the pitch, moving, turned every way; the default type.
std::vector<SideRunner> twenty_two_runners() {
  std::mt19937 rng(2017);
  std::uniform_real_distribution<double> x(-50, 50), y(-32, 32), v(-0.6, 0.6), body(-180, 180);
  std::vector<SideRunner> out;
  for (int k = 0; k < 22; ++k) {
    Player p;
    p.side = k < 11 ? Side::Left : Side::Right;
    p.unum = k % 11 + 1;
    p.state = player_state::kStand;
    p.position = {x(rng), y(rng)};
    p.velocity = {v(rng), v(rng)};
    p.body_deg = body(rng);
    out.push_back({p.ref(), runner_of(p, default_player_type())});
  }
  return out;
}

// Argument: the cell in centimetres (100: the window's grid while playing before 2026-12-20).
void BM_ControlGrid(benchmark::State& state) {
  const auto runners = twenty_two_runners();
  const double cell = static_cast<double>(state.range(0)) / 100;
  ControlGridRequest q;
  q.width = static_cast<int>(std::lround(105 / cell));
  q.height = static_cast<int>(std::lround(68 / cell));
  std::vector<float> out;
  for (auto _ : state) {
    control_grid(runners, q, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["texels"] = static_cast<double>(out.size());
}
BENCHMARK(BM_ControlGrid)->Arg(100)->Arg(40)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_ControlGridReference(benchmark::State& state) {
  const auto runners = twenty_two_runners();
  const FieldGeometry field;
  for (auto _ : state) benchmark::DoNotOptimize(pitch_control_grid(runners, field, 0.4, Side::Left).values.data());
}
BENCHMARK(BM_ControlGridReference)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
