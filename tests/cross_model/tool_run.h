#pragma once
/// \file tool_run.h
/// Running the command-line tools from the cross-model tests: a command line, its exit code and its
/// output in a log file.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace gw::test {

/// Runs `command` with stdout and stderr into `log`; returns the exit code (-1 when it did not exit).
inline int run_tool(const std::string& command, const std::string& log = "/dev/null") {
  const int status = std::system((command + " > " + log + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The whole text of `path` (empty when it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace gw::test
