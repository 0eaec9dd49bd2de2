// `vleader validate FILE...` and `vleader scenarios`.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader::cli {
namespace {

// A named setup: the lambda's capture list has commas, which the macro would split.
std::function<int()> setupValidate(CLI::App& sub, const GlobalOptions& g) {
  auto files = std::make_shared<std::vector<std::string>>();
  sub.add_option("files", *files, "Scenario or map files")->required();
  return [files, &g]() {
    int bad = 0;
    for (const auto& f : *files) {
      std::vector<std::string> warnings;
      const auto problems = validateFile(f, &warnings);
      // A warning (a weaker initial trajectory) is said, and does not fail the file.
      if (g.verbosity > 0)
        for (const auto& w : warnings) std::cerr << w << "\n";
      for (const auto& p : problems) std::cerr << p << "\n";
      if (!problems.empty()) {
        ++bad;
      } else if (g.verbosity > 0) {
        std::cout << f << ": ok" << (warnings.empty() ? "" : " (" + std::to_string(warnings.size()) + " warning(s))")
                  << "\n";
      }
    }
    return bad == 0 ? kSuccess : kBadInput;
  };
}
VLEADER_COMMAND("validate", "Check scenario and map files without running them", 60, setupValidate);

VLEADER_COMMAND("scenarios", "List the built-in scenarios (the files under scenarios/)", 70,
                [](CLI::App& sub, const GlobalOptions&) -> std::function<int()> {
                  return []() {
                    namespace fs = std::filesystem;
                    std::vector<fs::path> files;
                    for (const auto& e : fs::directory_iterator(scenariosDir()))
                      if (e.path().extension() == ".yaml") files.push_back(e.path());
                    std::sort(files.begin(), files.end());
                    for (const auto& f : files) {
                      try {
                        const Scenario s = loadScenario(f.string());
                        std::cout << f.stem().string() << "\t" << s.description << "\n";
                      } catch (const InputError& e) {
                        std::cout << f.stem().string() << "\t(invalid: " << e.what() << ")\n";
                      }
                    }
                    return kSuccess;
                  };
                });

}  // namespace
}  // namespace vleader::cli
