#pragma once
// Every subcommand lives in its own cmd_*.cpp and registers itself with VLEADER_COMMAND, so
// adding a command never edits main.cpp. The CLI decides what the user sees; the libraries do
// not print.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vleader/common/exit_code.hpp"

namespace vleader::cli {

struct GlobalOptions {
  int verbosity = 1;  ///< 0 quiet (-q), 1 normal, 2 verbose (-v)
  bool progress() const;  ///< progress on stderr: only when it is a terminal and not quiet
};

/// A subcommand's set-up: add options to `sub` and return the function run when it is chosen.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub, const GlobalOptions& g)>;

struct CommandInfo {
  std::string name;
  std::string description;
  int order;  ///< position in --help
  CommandSetup setup;
};

std::vector<CommandInfo>& commandRegistry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, int order, CommandSetup setup) {
    commandRegistry().push_back({std::move(name), std::move(description), order, std::move(setup)});
  }
};

#define VLEADER_COMMAND_CAT2(a, b) a##b
#define VLEADER_COMMAND_CAT(a, b) VLEADER_COMMAND_CAT2(a, b)
/// VLEADER_COMMAND("name", "one line", order, [](CLI::App& sub, const GlobalOptions& g) {...})
#define VLEADER_COMMAND(name, description, order, ...)                                               \
  static const ::vleader::cli::CommandRegistrar VLEADER_COMMAND_CAT(vleader_cmd_, __LINE__)(name, description, \
                                                                                          order, __VA_ARGS__)

/// Prints a message to stderr unless quiet.
void info(const GlobalOptions& g, const std::string& message);

/// Directory holding the built-in scenarios: share/vleader/scenarios relative to an installed
/// program, else the source tree's (a build tree's program).
std::string scenariosDir();

}  // namespace vleader::cli
