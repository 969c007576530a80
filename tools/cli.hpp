// Command-line parsing shared by the tools (CLI11).
#pragma once

#include <CLI/CLI.hpp>

namespace badatp::tools {

/// Parse the command line. Returns -1 to go on, or the exit status to end with: 0 after --help or
/// --version (printed by CLI11), 2 after a usage error (the message printed by CLI11).
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
}

}  // namespace badatp::tools
