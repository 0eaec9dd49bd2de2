#pragma once
// `run` and `plan` render their figures into DIR/figures unless --no-figures (docs/outputs.md).

#include <string>

#include "command.hpp"
#include "vleader/scenarios/scenario.hpp"

namespace vleader::cli {

/// Reads DIR back (as `vleader render` would) and writes DIR/figures/ (PNG, SVG or PDF) with the
/// scenario's render settings. Returns the number of figures written.
int renderFiguresFor(const std::string& dir, const RenderSpec& spec, const GlobalOptions& g);

}  // namespace vleader::cli
