#include "app/cli/cli_output.h"

#include <cstdarg>
#include <cstdio>
#include <ostream>
#include <string>

#include "app/cli/commands.h"
#include "text/safe_text.h"

namespace fieldlens::cli {

int CommandErrors::bad_usage(std::ostream& err, const std::string& message) const {
  print(err, "fieldlens %s: %s\n", command, text::terminal_safe(message).c_str());
  return kExitBadUsage;
}

int CommandErrors::failure(std::ostream& err, const std::string& message) const {
  print(err, "fieldlens %s: %s\n", command, text::terminal_safe(message).c_str());
  return kExitFailure;
}

void print(std::ostream& out, const char* format, ...) {
  char small[512];
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(small, sizeof small, format, args);
  va_end(args);
  if (n < 0) {
    va_end(again);
    return;
  }
  if (static_cast<std::size_t>(n) < sizeof small) {
    out.write(small, n);
  } else {
    std::string big(static_cast<std::size_t>(n) + 1, '\0');
    std::vsnprintf(big.data(), big.size(), format, again);
    out.write(big.data(), n);
  }
  va_end(again);
  out.flush();
}

}  // namespace fieldlens::cli
