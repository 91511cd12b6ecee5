#pragma once
/// \file command_line.h
/// Command-line parsing for the tools with the project's exit codes: a bad command line is bad input
/// (exit 2, like a bad scene key) rather than CLI11's own codes (104-114); --help and --version exit 0.
#include <optional>

#include <CLI/CLI.hpp>

#include "common/errors.h"

namespace gw::apps {

/// Parses `argv` into `app`. Returns the exit code when the tool must stop here (help or version
/// printed: 0; a parse error, printed by CLI11 on stderr: gw::kExitInput), or nullopt to go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int cli_code = app.exit(e);
    return cli_code == 0 ? 0 : kExitInput;
  }
  return std::nullopt;
}

}  // namespace gw::apps
