#pragma once
// Runs a program to completion and keeps what it printed: no shell in between, so no argument
// is ever read as shell syntax (a config path with a quote or a `;` is just a path).

#include <string>
#include <vector>

namespace taut::launch {

struct Captured {
  int status = -1;  // the exit status: 127 if it could not be run, -1 if killed by a signal
  std::string out;  // its standard output (and standard error, if merged)
};

// `program` is a path (see find_program); `args` follow it as argv[1..].
Captured run_captured(const std::string& program, const std::vector<std::string>& args,
                      bool merge_stderr = false);

}  // namespace taut::launch
