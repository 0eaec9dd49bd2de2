// vleader: the command line (docs/outputs.md). Parses, calls the libraries, writes outputs.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <vector>

#include "command.hpp"
#include "vleader/common/exit_code.hpp"
#include "vleader/common/version.hpp"

namespace vleader::cli {

std::vector<CommandInfo>& commandRegistry() {
  static std::vector<CommandInfo> registry;
  return registry;
}

bool GlobalOptions::progress() const { return verbosity > 0 && ::isatty(STDERR_FILENO); }

void info(const GlobalOptions& g, const std::string& message) {
  if (g.verbosity > 0) std::cerr << message << "\n";
}

std::string scenariosDir() {
  namespace fs = std::filesystem;
  // An installed program: <prefix>/bin/vleader beside <prefix>/share/vleader/scenarios, wherever
  // the prefix was moved (the .deb, `cmake --install --prefix`).
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (self.parent_path() / VLEADER_DATA_FROM_BIN / "scenarios").lexically_normal();
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return std::string(VLEADER_SOURCE_DIR) + "/scenarios";  // a build tree's program
}

}  // namespace vleader::cli

int main(int argc, char** argv) {
  using namespace vleader::cli;
  CLI::App app{"vleader: formations of quadrotors led by a dynamic virtual leader (plan, simulate, draw)"};
  app.set_version_flag("--version", std::string("vleader ") + vleader::vleaderVersion());
  app.require_subcommand(1);
  GlobalOptions g;
  bool verbose = false, quiet = false;
  app.add_flag("-v,--verbose", verbose, "More messages on stderr");
  app.add_flag("-q,--quiet", quiet, "No messages on stderr");

  auto registry = commandRegistry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  for (const auto& c : registry) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    // Also after the subcommand (`vleader run -q x.yaml`), into the same flags.
    sub->add_flag("-v,--verbose", verbose, "More messages on stderr (run: a line per step)");
    sub->add_flag("-q,--quiet", quiet, "No messages on stderr");
    commands.emplace_back(sub, c.setup(*sub, g));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? vleader::kSuccess : vleader::kBadInput;
  }
  g.verbosity = quiet ? 0 : (verbose ? 2 : 1);
  for (auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    return vleader::runCommand(run, std::cerr);
  }
  return vleader::kBadInput;
}
