// Which GL driver files the window loads on a thread of its own at launch, and that it does.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include "app/gui/driver_preload.h"

namespace fieldlens::gui {
namespace {

using Files = std::vector<std::string>;

TEST(DriverPreload, MesaVendorThenItsDriverBesideTheVendorLibrary) {
  EXPECT_EQ(driver_files_to_preload(nullptr, nullptr, "/usr/lib/x86_64-linux-gnu/dri"),
            (Files{"libGLX_mesa.so.0", "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"}));
  EXPECT_EQ(driver_files_to_preload("mesa", "", "/usr/lib64/dri"), (Files{"libGLX_mesa.so.0", "/usr/lib64/dri/swrast_dri.so"}));
  // No directory known yet: only the vendor library.
  EXPECT_EQ(driver_files_to_preload(nullptr, nullptr, ""), Files{"libGLX_mesa.so.0"});
}

TEST(DriverPreload, LibglDriversPathComesFirstAsInMesa) {
  EXPECT_EQ(driver_files_to_preload(nullptr, "/opt/mesa/dri::/home/me/dri", "/usr/lib/dri"),
            (Files{"libGLX_mesa.so.0", "/opt/mesa/dri/swrast_dri.so", "/home/me/dri/swrast_dri.so",
                   "/usr/lib/dri/swrast_dri.so"}));
}

TEST(DriverPreload, AnotherVendorGetsOnlyItsOwnLibrary) {
  EXPECT_EQ(driver_files_to_preload("nvidia", "/opt/mesa/dri", "/usr/lib/dri"), Files{"libGLX_nvidia.so.0"});
}

TEST(DriverPreload, DriDirectoryIsBesideTheVendorLibrary) {
  EXPECT_EQ(dri_dir_beside("/usr/lib/x86_64-linux-gnu/libGLX_mesa.so.0"), "/usr/lib/x86_64-linux-gnu/dri");
  EXPECT_EQ(dri_dir_beside("/lib/libGLX_mesa.so.0"), "/lib/dri");
  EXPECT_EQ(dri_dir_beside("libGLX_mesa.so.0"), "");
  EXPECT_EQ(dri_dir_beside(""), "");
}

// Mesa is a dependency of the project (setup.sh): its vendor library and driver load, and a
// later dlopen of the driver (as Mesa's loader does) finds it already there.
TEST(DriverPreload, LoadsMesasGlxLibraryAndDriver) {
  DriverPreload preload;
  preload.glfw_ready();
  preload.wait();
  ASSERT_EQ(preload.loaded().size(), 2u) << "libGLX_mesa.so.0 or its swrast_dri.so did not load";
  EXPECT_NE(preload.loaded()[0].find("libGLX_mesa.so.0"), std::string::npos) << preload.loaded()[0];
  EXPECT_NE(preload.loaded()[1].find("/dri/swrast_dri.so"), std::string::npos) << preload.loaded()[1];
  EXPECT_NE(dlopen(preload.loaded()[1].c_str(), RTLD_NOW | RTLD_NOLOAD), nullptr);
}

// Destroyed before glfwInit (the window could not start): nothing is loaded, and it does not hang.
TEST(DriverPreload, CancelledBeforeGlfwLoadsNothing) {
  if (void* loaded = dlopen("libGLX_mesa.so.0", RTLD_LAZY | RTLD_NOLOAD)) {
    dlclose(loaded);
    GTEST_SKIP() << "libGLX_mesa is loaded already (an earlier test of this process opened a window); "
                    "ctest runs each test in a process of its own";
  }
  std::unique_ptr<DriverPreload> preload = std::make_unique<DriverPreload>();
  preload.reset();
  EXPECT_EQ(dlopen("libGLX_mesa.so.0", RTLD_LAZY | RTLD_NOLOAD), nullptr);
}

}  // namespace
}  // namespace fieldlens::gui
