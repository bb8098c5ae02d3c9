#pragma once
// A cache directory for libX11's compiled Compose table. glfwInit opens X's local input method
// (what turns dead keys and Compose sequences into text for ImGui's text boxes), and that
// compiles the locale's Compose file (en_US.UTF-8: 0.5 MB of text, 15-20 ms of the main
// thread's CPU at launch on this VM) unless libX11 finds it compiled already. libX11 keeps
// that cache in $XCOMPOSECACHE or ~/.compose-cache, but only for a user other than root, and
// only when the directory exists: it never makes one. The window names one of its own under
// the XDG cache directory, so a launch after the first reads the compiled table (94444cc:BENCHMARKS.md
// "App: launch, 2026-12-15 13:00-14:50"). Root (as CI and the measuring scripts run) gets no
// cache from libX11 either way, except a system one in /var/cache/libx11/compose/.
#include <optional>
#include <string>

namespace fieldlens::gui {

// What the choice depends on, read from the process (see use_compose_cache).
struct ComposeCacheContext {
  bool root_or_set_id = false;            // euid 0, or real and effective ids differ
  const char* xcomposecache = nullptr;    // the user's own XCOMPOSECACHE wins
  const char* xdg_cache_home = nullptr;
  const char* home = nullptr;
  bool home_compose_cache_exists = false;  // ~/.compose-cache: libX11 uses that already
};

// The directory to name in XCOMPOSECACHE: $XDG_CACHE_HOME/fieldlens/compose, else
// ~/.cache/fieldlens/compose; nullopt when libX11 would not use it or has a cache already.
std::optional<std::string> compose_cache_dir(const ComposeCacheContext& context);

// Before glfwInit: makes that directory (mode 0700, as libX11 wants it: the user's own, not
// writable by others) and sets XCOMPOSECACHE to it. Does nothing when not needed or when the
// directory cannot be made (libX11 then compiles the table as before).
void use_compose_cache();

}  // namespace fieldlens::gui
