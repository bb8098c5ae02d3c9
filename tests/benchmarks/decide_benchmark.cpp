// What-if and decide costs per edit: applying the layer, deciding the whole world with its
// JSON, and saving / loading a scene file's text.
#include <benchmark/benchmark.h>

#include "app/cli/decision_json.h"
#include "app/scene/embedded_formations.h"
#include "app/scene/scene_file.h"
#include "model/world_decisions.h"

namespace {

using namespace fieldlens;

scene::Scene edited_scene() {
  scene::Scene s = scene::sandbox_scene("4-4-2", "4-3-3");
  s.world.play_mode = model::PlayMode::PlayOn;
  s.what_if.move_ball(model::Vec2(20, 5));
  s.what_if.move_player(model::PlayerRef{model::Side::Left, 9}, model::Vec2(20.5, 5));
  s.what_if.set_body(model::PlayerRef{model::Side::Left, 9}, 30);
  s.what_if.remove_player(model::PlayerRef{model::Side::Right, 6});
  return s;
}

void BM_WhatIfApply(benchmark::State& state) {
  const scene::Scene s = edited_scene();
  for (auto _ : state) benchmark::DoNotOptimize(s.what_if.apply(s.world));
}
BENCHMARK(BM_WhatIfApply);

void BM_DecideWithJson(benchmark::State& state) {
  const scene::Scene s = edited_scene();
  const std::array<model::Formation, 2> f = {scene::embedded_formation("4-4-2").value(),
                                             scene::embedded_formation("4-3-3").value()};
  for (auto _ : state) {
    const model::WorldState w = s.edited_world();
    const model::WorldDecisions d = model::decide_all(w, s.field, s.player_types, f, s.params);
    benchmark::DoNotOptimize(cli::decisions_to_json(w, d, s.field, s.player_types, s.params));
  }
}
BENCHMARK(BM_DecideWithJson)->Unit(benchmark::kMicrosecond);

void BM_SceneSave(benchmark::State& state) {
  const scene::Scene s = edited_scene();
  for (auto _ : state) benchmark::DoNotOptimize(scene::scene_to_text(s));
}
BENCHMARK(BM_SceneSave)->Unit(benchmark::kMicrosecond);

void BM_SceneLoad(benchmark::State& state) {
  const std::string text = scene::scene_to_text(edited_scene());
  for (auto _ : state) benchmark::DoNotOptimize(scene::scene_from_text(text, "bench.json"));
}
BENCHMARK(BM_SceneLoad)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
