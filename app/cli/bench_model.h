#pragma once
// The model's built-in benchmarks (see bench_registry.h). Each returns a median in ms.

namespace fieldlens::cli::bench_model {

double grid_s();       // ShootingGrid S + xi, 1050 x 680, 11 opponents
double grid_scalar();  // the scalar double oracle of the same grid
double grid_d();       // ShootingGrid Defensive, 1050 x 680
double decide_all();   // decide_all on 22 players

}  // namespace fieldlens::cli::bench_model
