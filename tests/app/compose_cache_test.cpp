// Where the window asks libX11 to keep its compiled Compose table, and when it does not.
#include <gtest/gtest.h>

#include "app/gui/compose_cache.h"

namespace fieldlens::gui {
namespace {

ComposeCacheContext user(const char* home) {
  ComposeCacheContext c;
  c.home = home;
  return c;
}

TEST(ComposeCache, AUsersOwnCacheDirectoryUnderXdgCacheHomeOrHome) {
  EXPECT_EQ(compose_cache_dir(user("/home/ann")), "/home/ann/.cache/fieldlens/compose");
  ComposeCacheContext xdg = user("/home/ann");
  xdg.xdg_cache_home = "/var/tmp/ann-cache";
  EXPECT_EQ(compose_cache_dir(xdg), "/var/tmp/ann-cache/fieldlens/compose");
  // A relative XDG_CACHE_HOME is ignored (XDG base directory spec), an empty one too.
  xdg.xdg_cache_home = "cache";
  EXPECT_EQ(compose_cache_dir(xdg), "/home/ann/.cache/fieldlens/compose");
  xdg.xdg_cache_home = "";
  EXPECT_EQ(compose_cache_dir(xdg), "/home/ann/.cache/fieldlens/compose");
}

TEST(ComposeCache, NoneWhereLibX11WouldNotUseItOrHasOneAlready) {
  ComposeCacheContext root = user("/root");
  root.root_or_set_id = true;  // libX11 ignores XCOMPOSECACHE for root and set-id programs
  EXPECT_FALSE(compose_cache_dir(root));
  ComposeCacheContext own = user("/home/ann");
  own.xcomposecache = "/home/ann/my-compose-cache";  // the user's own choice stays
  EXPECT_FALSE(compose_cache_dir(own));
  ComposeCacheContext classic = user("/home/ann");
  classic.home_compose_cache_exists = true;  // ~/.compose-cache: libX11 caches there already
  EXPECT_FALSE(compose_cache_dir(classic));
  EXPECT_FALSE(compose_cache_dir(user(nullptr)));
  EXPECT_FALSE(compose_cache_dir(user("")));
  EXPECT_FALSE(compose_cache_dir(user("relative/home")));
}

}  // namespace
}  // namespace fieldlens::gui
