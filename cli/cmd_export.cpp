// `vleader export TARGET`: the formats other tools read (docs/import.md "Export to Gazebo",
// docs/outputs.md). Each target's arguments and work are in its cmd_export_*.cpp.

#include <algorithm>
#include <memory>

#include "export_command.hpp"

namespace vleader::cli {

std::vector<CommandInfo>& exportTargets() {
  static std::vector<CommandInfo> targets;
  return targets;
}

namespace {

std::function<int()> setupExport(CLI::App& sub, const GlobalOptions& g) {
  sub.require_subcommand(1);
  auto targets = exportTargets();
  std::sort(targets.begin(), targets.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  auto runs = std::make_shared<std::vector<std::pair<CLI::App*, std::function<int()>>>>();
  for (const auto& t : targets) {
    CLI::App* target = sub.add_subcommand(t.name, t.description);
    runs->emplace_back(target, t.setup(*target, g));
  }
  return [runs]() {
    for (auto& [target, run] : *runs)
      if (target->parsed()) return run();
    return int(kBadInput);
  };
}
VLEADER_COMMAND("export", "Write a map or a result in another tool's format (sdf: Gazebo world)", 45, setupExport);

}  // namespace
}  // namespace vleader::cli
