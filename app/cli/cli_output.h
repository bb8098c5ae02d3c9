#pragma once
// How the command bodies write: to the streams they are given (std::cout / std::cerr from
// the CLI, string streams in tests and the end-to-end fuzz), so each runs in-process too.
// Every string that did not come from the program itself goes through text::terminal_safe
// (text) or text::json_dump (JSON) on its way out.
#include <iosfwd>
#include <string>

namespace fieldlens::cli {

// printf into a stream.
[[gnu::format(printf, 2, 3)]] void print(std::ostream& out, const char* format, ...);

// One command's error lines, "fieldlens COMMAND: MESSAGE", the message terminal_safe as a whole
// (it quotes paths, arguments and log bytes); each returns the exit code (commands.h).
struct CommandErrors {
  const char* command;
  int bad_usage(std::ostream& err, const std::string& message) const;  // kExitBadUsage
  int failure(std::ostream& err, const std::string& message) const;    // kExitFailure
};

}  // namespace fieldlens::cli
