#pragma once
// `vleader export TARGET ...`: each target (sdf, mrs) lives in its own cmd_export_*.cpp and
// registers itself here, as the top-level commands do in command.hpp.

#include <string>
#include <utility>
#include <vector>

#include "command.hpp"

namespace vleader::cli {

std::vector<CommandInfo>& exportTargets();

struct ExportTargetRegistrar {
  ExportTargetRegistrar(std::string name, std::string description, int order, CommandSetup setup) {
    exportTargets().push_back({std::move(name), std::move(description), order, std::move(setup)});
  }
};

}  // namespace vleader::cli
