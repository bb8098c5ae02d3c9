// The command line's conventions of the field, as a user types them: --version, and bad
// rcssmonitor-style options (each error names the option, exit 2, before any window).
#include <gtest/gtest.h>

#include <string>

#include "tests/support/cli_run.h"

namespace fieldlens {
namespace {

using test::run_fieldlens;
using test::Stderr;

TEST(GuiOptions, VersionPrintsTheProjectVersion) {
  const auto run = run_fieldlens("--version", Stderr::Merge);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.output, std::string("fieldlens ") + FIELDLENS_VERSION + "\n");
}

TEST(GuiOptions, BadGeometryNamesTheOption) {
  for (const char* bad : {"abc", "900", "900x", "x600", "10x10", "900x600x3", "99999x600"}) {
    const auto run = run_fieldlens(std::string("--geometry ") + bad, Stderr::Merge, "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_NE(run.output.find("--geometry"), std::string::npos) << bad << ": " << run.output;
  }
}

TEST(GuiOptions, ServerHostAndConnectTogetherAreAUsageError) {
  const auto run = run_fieldlens("--server-host 127.0.0.1 --connect 127.0.0.1:6000", Stderr::Merge);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--server-host"), std::string::npos) << run.output;
}

TEST(GuiOptions, ServerPortOutOfRangeNamesTheOption) {
  const auto run = run_fieldlens("--server-port 70000", Stderr::Merge);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--server-port"), std::string::npos) << run.output;
}

TEST(GuiOptions, BadDebugPortOrHostNamesTheOption) {
  for (const char* bad : {"--debug-port 70000", "--debug-port -1", "--debug-port x", "--debug-host ''",
                          "--debug-host 127.0.0.1:6032"}) {
    const auto run = run_fieldlens(bad, Stderr::Merge, "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(run.exit_code, 2) << bad;
    const std::string option = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(run.output.find(option), std::string::npos) << bad << ": " << run.output;
  }
}

}  // namespace
}  // namespace fieldlens
