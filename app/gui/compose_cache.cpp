#include "app/gui/compose_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace fieldlens::gui {

std::optional<std::string> compose_cache_dir(const ComposeCacheContext& context) {
  if (context.root_or_set_id || context.home_compose_cache_exists) return std::nullopt;
  if (context.xcomposecache && *context.xcomposecache) return std::nullopt;
  // XDG: a relative XDG_CACHE_HOME is to be ignored.
  if (context.xdg_cache_home && context.xdg_cache_home[0] == '/')
    return std::string(context.xdg_cache_home) + "/fieldlens/compose";
  if (context.home && context.home[0] == '/') return std::string(context.home) + "/.cache/fieldlens/compose";
  return std::nullopt;
}

namespace {

bool is_directory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// mkdir -p with mode 0700 for the parts it makes.
bool make_directories(const std::string& path) {
  for (std::size_t slash = path.find('/', 1); slash != std::string::npos; slash = path.find('/', slash + 1)) {
    const std::string part = path.substr(0, slash);
    if (mkdir(part.c_str(), 0700) != 0 && errno != EEXIST) return false;
  }
  return (mkdir(path.c_str(), 0700) == 0 || errno == EEXIST) && is_directory(path);
}

}  // namespace

void use_compose_cache() {
  ComposeCacheContext context;
  context.root_or_set_id = geteuid() == 0 || getuid() != geteuid() || getgid() != getegid();
  context.xcomposecache = std::getenv("XCOMPOSECACHE");
  context.xdg_cache_home = std::getenv("XDG_CACHE_HOME");
  context.home = std::getenv("HOME");
  if (context.home && *context.home) context.home_compose_cache_exists = is_directory(std::string(context.home) + "/.compose-cache");
  const std::optional<std::string> dir = compose_cache_dir(context);
  if (!dir || !make_directories(*dir)) return;
  setenv("XCOMPOSECACHE", dir->c_str(), /*overwrite=*/0);
}

}  // namespace fieldlens::gui
