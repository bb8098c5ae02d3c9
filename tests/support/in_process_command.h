#pragma once
// Runs one of the CLI's command bodies in-process (run_info, run_decide, ...: each takes its
// options and the streams it prints to) and keeps its exit code and both outputs. A body
// that throws fails the test: in the CLI it would end in std::terminate's abort().
#include <gtest/gtest.h>

#include <exception>
#include <sstream>
#include <string>

namespace fieldlens::test {

struct CommandOutput {
  int code = -1;
  std::string out, err;
};

template <class Options, class Body>
CommandOutput run_command(const Options& options, Body body) {
  std::ostringstream out, err;
  CommandOutput o;
  try {
    o.code = body(options, out, err);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw: " << e.what();
  }
  o.out = out.str();
  o.err = err.str();
  return o;
}

}  // namespace fieldlens::test
