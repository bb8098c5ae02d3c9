// Shooting_Success over the pitch at 0.1 m (1050 x 680 cells) with 11 opponents: the plain
// scalar double loop (the oracle) against the vectorised ShootingGrid.
#include <benchmark/benchmark.h>

#include <random>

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

}  // namespace

BENCHMARK_MAIN();
