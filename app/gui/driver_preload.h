#pragma once
// Mesa's GLX vendor library and its DRI driver (with libLLVM), loaded on a thread of their own
// while the main thread starts GLFW. Loading them is 75-100 ms of CPU (libLLVM's relocations
// over 9 MB of data, LLVM's static constructors) that the first glX call would otherwise spend
// on the main thread. When GLX later opens the same files the dynamic loader finds them loaded
// (it matches files by device and inode; Mesa's *_dri.so are one file under many names).
// Nothing depends on it: when a file is missing or fails to load, GLX loads what it needs
// itself, as before (94444cc:BENCHMARKS.md "App: launch"). On a display whose GLX is another
// vendor's (NVIDIA's, unless __GLX_VENDOR_LIBRARY_NAME names it) the load is wasted work on
// that thread: which vendor serves the display is known only once GLX asks the X server.
//
// A dlopen or dlsym waits while another thread's dlopen runs, and glfwInit dlopens six X
// extension libraries right after it connects to X: the thread starts loading only once
// those are in (libX11-xcb.so.1 is GLFW 3.3's last), or when glfwInit returned (glfw_ready()),
// so the rest of glfwInit (the X input method, ~12 ms) runs beside it instead of after it.
#include <atomic>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace fieldlens::gui {

// The files to load, in order: the GLX vendor library (libGLX_<vendor>.so.0; the vendor from
// __GLX_VENDOR_LIBRARY_NAME, else mesa) and, for mesa, the DRI driver candidates
// (swrast_dri.so in each directory of LIBGL_DRIVERS_PATH, which Mesa searches first, then in
// `default_dri_dir`); the first candidate that exists is the one to load.
// `vendor_env` and `drivers_path_env` are those variables (nullptr: unset).
std::vector<std::string> driver_files_to_preload(const char* vendor_env, const char* drivers_path_env,
                                                 std::string_view default_dri_dir);

// Mesa's default DRI directory: "dri" beside the loaded vendor library, e.g.
// /usr/lib/x86_64-linux-gnu/libGLX_mesa.so.0 -> /usr/lib/x86_64-linux-gnu/dri; empty when
// the path has no directory.
std::string dri_dir_beside(std::string_view vendor_library_path);

class DriverPreload {
 public:
  // Starts the thread when `start` (LaunchTuning::driver_preload).
  explicit DriverPreload(bool start = true);
  ~DriverPreload();  // waits for the thread (which does not start loading if it has not yet)
  DriverPreload(const DriverPreload&) = delete;
  DriverPreload& operator=(const DriverPreload&) = delete;

  void glfw_ready() { glfw_ready_ = true; }  // glfwInit returned: load now if not yet
  void wait();                                // until the thread is done
  // After wait(): the files loaded (the vendor library first), empty when none.
  const std::vector<std::string>& loaded() const { return loaded_; }

 private:
  void run();

  std::atomic<bool> glfw_ready_{false};
  std::atomic<bool> cancelled_{false};
  std::vector<std::string> loaded_;
  std::thread thread_;
};

}  // namespace fieldlens::gui
