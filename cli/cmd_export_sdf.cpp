// `vleader export sdf MAP|SCENARIO|RESULT_DIR -o WORLD.sdf`: the obstacles as a Gazebo world
// (docs/import.md, "Export to Gazebo"); the importers library writes it.

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "export_command.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/importers/world_export.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader::cli {
namespace {

namespace fs = std::filesystem;

struct ExportSdfArgs {
  std::string input;
  std::string output;
  std::string mesh_dir;
  WorldExportOptions options;
};

// The obstacles of a result directory (its scene.json), a scenario or a map file, and a name for
// the world: the scenario's, else the file's stem.
std::vector<Obstacle> obstaclesOf(const std::string& input, std::string* name) {
  if (fs::is_directory(input)) {
    const SceneFile scene = readSceneJson((fs::path(input) / "scene.json").string());
    *name = scene.scenario;
    return scene.obstacles;
  }
  if (detectFileKind(input) == VleaderFileKind::Scenario) {
    const Scenario s = loadScenario(input);
    *name = s.name;
    return s.obstacles;
  }
  *name = fs::path(input).stem().string();
  return loadMap(input);
}

std::function<int()> setupExportSdf(CLI::App& sub, const GlobalOptions& g) {
  auto a = std::make_shared<ExportSdfArgs>();
  sub.add_option("input", a->input, "Map file, scenario file or result directory (its scene.json)")->required();
  sub.add_option("-o,--output", a->output, "World file to write (.sdf or .world); hull meshes go beside it")
      ->required();
  sub.add_option("--mesh-dir", a->mesh_dir,
                 "Directory of the hull meshes, relative to the world file (default: WORLD_meshes, after -o's stem)");
  sub.add_option("--latitude", a->options.latitude_deg, "[deg] WGS84 latitude of the map origin")
      ->check(CLI::Range(-90.0, 90.0))
      ->capture_default_str();
  sub.add_option("--longitude", a->options.longitude_deg, "[deg] WGS84 longitude of the map origin")
      ->check(CLI::Range(-180.0, 180.0))
      ->capture_default_str();
  sub.add_option("--elevation", a->options.elevation, "[m] elevation of the map origin")->capture_default_str();
  return [a, &g]() {
    resolveOutputFile(a->output);  // a refused output path is bad input before any work
    std::string name;
    const std::vector<Obstacle> obstacles = obstaclesOf(a->input, &name);
    a->options.world_name = name.empty() ? "vleader" : name;
    // Beside the world and named after it, so two worlds exported into one directory keep apart.
    a->options.mesh_dir = a->mesh_dir.empty() ? fs::path(a->output).stem().string() + "_meshes" : a->mesh_dir;
    WorldExport world;
    try {
      world = exportWorld(obstacles, a->options);
    } catch (const std::invalid_argument& e) {  // a flat hull: the input's fault, named with it
      InputLocation where;
      where.file = fs::is_directory(a->input) ? (fs::path(a->input) / "scene.json").string() : a->input;
      throw InputError(where, e.what());
    }
    writeWorldExport(a->output, world);
    info(g, "wrote " + a->output + ": " + std::to_string(obstacles.size()) + " obstacles (" +
                std::to_string(world.meshes.size()) + " hull meshes in " + a->options.mesh_dir + "/) and a ground plane");
    return int(kSuccess);
  };
}
const ExportTargetRegistrar kSdf("sdf", "Gazebo world (SDFormat 1.7) of a map, scenario or result's obstacles", 10,
                                 setupExportSdf);

}  // namespace
}  // namespace vleader::cli
