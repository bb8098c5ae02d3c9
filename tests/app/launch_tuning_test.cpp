// The launch tuning read from an environment: every tuning on unless its switch is set to 1,
// each switch turning off only its own, and the measurement hooks.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "app/gui/launch_tuning.h"

namespace fieldlens::gui {
namespace {

LaunchTuning tuning_with(const std::map<std::string, std::string>& env) {
  return launch_tuning_from([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

struct Switch {
  const char* variable;
  bool LaunchTuning::*tuning;
};
const Switch kSwitches[] = {
    {"FIELDLENS_NO_HUGE_PAGES", &LaunchTuning::huge_pages},
    {"FIELDLENS_NO_KEEP_FREED_MEMORY", &LaunchTuning::keep_freed_memory},
    {"FIELDLENS_NO_DRIVER_PRELOAD", &LaunchTuning::driver_preload},
    {"FIELDLENS_GLFW_CONTEXT", &LaunchTuning::own_glx_context},
    {"FIELDLENS_NO_SHM_PREFAULT", &LaunchTuning::shm_prefault},
    {"FIELDLENS_FULL_REDRAW", &LaunchTuning::partial_redraw},
    {"FIELDLENS_LLVMPIPE_THREADS", &LaunchTuning::llvmpipe_one_thread},
    {"FIELDLENS_NO_COMPOSE_CACHE", &LaunchTuning::compose_cache},
    {"FIELDLENS_SHADER_CONTROL_FIELD", &LaunchTuning::cpu_control_field},
};

TEST(LaunchTuning, AnEmptyEnvironmentHasEveryTuningOnAndNoHook) {
  const LaunchTuning t = tuning_with({});
  for (const Switch& s : kSwitches) EXPECT_TRUE(t.*s.tuning) << s.variable;
  EXPECT_EQ(t.exit_after_frames, 0);
  EXPECT_TRUE(t.screenshot_at_exit.empty());
  EXPECT_FALSE(t.autoplay || t.trace_startup || t.exit_when_loaded || t.trace_view);
}

TEST(LaunchTuning, EachSwitchTurnsOffItsOwnTuningOnly) {
  for (const Switch& s : kSwitches) {
    const LaunchTuning t = tuning_with({{s.variable, "1"}});
    for (const Switch& other : kSwitches)
      EXPECT_EQ(t.*other.tuning, other.tuning != s.tuning) << s.variable << " set, " << other.variable;
  }
}

TEST(LaunchTuning, ASwitchSetToAnythingButOneLeavesTheTuningOn) {
  for (const char* value : {"0", "", "yes"})
    EXPECT_TRUE(tuning_with({{"FIELDLENS_FULL_REDRAW", value}}).partial_redraw) << "'" << value << "'";
}

TEST(LaunchTuning, MeasurementHooks) {
  const LaunchTuning t = tuning_with({{"FIELDLENS_EXIT_AFTER_FRAMES", "12"},
                                      {"FIELDLENS_SCREENSHOT_AT_EXIT", "/tmp/last.png"},
                                      {"FIELDLENS_AUTOPLAY", "1"},
                                      {"FIELDLENS_TRACE_STARTUP", "1"},
                                      {"FIELDLENS_EXIT_WHEN_LOADED", "1"},
                                      {"FIELDLENS_TRACE_VIEW", "1"}});
  EXPECT_EQ(t.exit_after_frames, 12);
  EXPECT_EQ(t.screenshot_at_exit, "/tmp/last.png");
  EXPECT_TRUE(t.autoplay && t.trace_startup && t.exit_when_loaded && t.trace_view);
  for (const Switch& s : kSwitches) EXPECT_TRUE(t.*s.tuning) << s.variable;
}

}  // namespace
}  // namespace fieldlens::gui
