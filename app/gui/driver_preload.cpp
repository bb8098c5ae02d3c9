#include "app/gui/driver_preload.h"

#include <dlfcn.h>
#include <link.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace fieldlens::gui {

std::vector<std::string> driver_files_to_preload(const char* vendor_env, const char* drivers_path_env,
                                                 std::string_view default_dri_dir) {
  const std::string vendor = vendor_env && *vendor_env ? vendor_env : "mesa";
  std::vector<std::string> out{"libGLX_" + vendor + ".so.0"};
  if (vendor != "mesa") return out;
  const std::string_view paths = drivers_path_env ? drivers_path_env : "";
  for (std::size_t begin = 0; begin < paths.size();) {
    const std::size_t end = std::min(paths.find(':', begin), paths.size());
    if (end > begin) out.push_back(std::string(paths.substr(begin, end - begin)) + "/swrast_dri.so");
    begin = end + 1;
  }
  if (!default_dri_dir.empty()) out.push_back(std::string(default_dri_dir) + "/swrast_dri.so");
  return out;
}

std::string dri_dir_beside(std::string_view vendor_library_path) {
  const std::size_t slash = vendor_library_path.rfind('/');
  if (slash == std::string_view::npos || slash == 0) return {};
  return std::string(vendor_library_path.substr(0, slash)) + "/dri";
}

namespace {

// Where the dynamic loader found `handle`'s file.
std::string path_of(void* handle) {
  link_map* map = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || !map->l_name) return {};
  return map->l_name;
}

bool is_loaded(const char* soname) {
  void* handle = dlopen(soname, RTLD_LAZY | RTLD_NOLOAD);
  if (handle) dlclose(handle);
  return handle != nullptr;
}

}  // namespace

DriverPreload::DriverPreload(bool start) {
  if (!start) return;
  thread_ = std::thread([this] { run(); });
}

DriverPreload::~DriverPreload() {
  cancelled_ = true;
  wait();
}

void DriverPreload::wait() {
  if (thread_.joinable()) thread_.join();
}

void DriverPreload::run() {
  prctl(PR_SET_NAME, "fieldlens:gl");
  using namespace std::chrono_literals;
  while (!glfw_ready_ && !cancelled_ && !is_loaded("libX11-xcb.so.1")) std::this_thread::sleep_for(500us);
  // GLFW's last dlopen and dlsym calls follow libX11-xcb's within microseconds.
  if (!glfw_ready_) std::this_thread::sleep_for(1ms);
  if (cancelled_) return;
  const char* vendor_env = std::getenv("__GLX_VENDOR_LIBRARY_NAME");
  const std::vector<std::string> vendor_only = driver_files_to_preload(vendor_env, nullptr, {});
  // The flags GLVND opens a vendor library with, and Mesa's loader its driver, so that their
  // own dlopen later has nothing left to do.
  void* vendor = dlopen(vendor_only.front().c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!vendor) return;
  std::vector<std::string> loaded{path_of(vendor)};
  const std::vector<std::string> files =
      driver_files_to_preload(vendor_env, std::getenv("LIBGL_DRIVERS_PATH"), dri_dir_beside(loaded.front()));
  for (std::size_t i = 1; i < files.size(); ++i) {
    if (access(files[i].c_str(), R_OK) != 0) continue;
    if (dlopen(files[i].c_str(), RTLD_NOW | RTLD_GLOBAL)) loaded.push_back(files[i]);
    break;  // the first driver found is the one Mesa would take
  }
  loaded_ = std::move(loaded);
}

}  // namespace fieldlens::gui
