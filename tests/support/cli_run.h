#pragma once
// Runs the `fieldlens` binary through the shell, as a user would, and keeps its exit code
// and output. FIELDLENS_BINARY is the path CMake passes to each test that uses it.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace fieldlens::test {

struct CliRun {
  int exit_code = -1;
  std::string output;
};

enum class Stderr { Discard, Merge };

// `env_prefix` goes before the binary, e.g. "env -u DISPLAY".
inline CliRun run_fieldlens(const std::string& args, Stderr stderr_mode = Stderr::Discard,
                            const std::string& env_prefix = "") {
  std::string command = env_prefix.empty() ? std::string() : env_prefix + " ";
  command += std::string(FIELDLENS_BINARY) + " " + args;
  command += stderr_mode == Stderr::Merge ? " 2>&1" : " 2>/dev/null";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buf{};
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) run.output.append(buf.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace fieldlens::test
