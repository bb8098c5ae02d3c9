// Placeholder until the GUI exists.
#include <cstdio>

#include "app/cli/commands.h"

namespace fieldlens::cli {

int run_gui(const GuiOptions&) {
  std::fprintf(stderr, "fieldlens: the GUI is not built yet; try `fieldlens eval --help`\n");
  return kExitFailure;
}

}  // namespace fieldlens::cli
