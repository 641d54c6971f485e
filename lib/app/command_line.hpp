#pragma once
// One shape for every driver's command line: CLI11 with --help (options, exit codes); a
// parse error is one line on stderr and exit code 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>

namespace activesurf {

// For options naming a file: an empty name ("--output ''") would leave the user asking where
// the file went; refused like any other malformed option.
inline const CLI::Validator non_empty_path(
    [](std::string& value) { return value.empty() ? std::string("a file name must not be empty") : std::string(); },
    "PATH");

// nullopt: go on; otherwise the exit code (0 after --help).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return 2;
  }
  return std::nullopt;
}

}  // namespace activesurf
