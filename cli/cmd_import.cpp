// `vleader import MESH -o MAP.yaml`: CAD mesh -> convex obstacles (map file) + preview figure
// (docs/import.md). The importers library does the work; this file only parses, reports and writes.

#include <sys/resource.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <new>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "progress_line.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/importers/mesh_import.hpp"
#include "vleader/importers/world_import.hpp"
#include "vleader/render/figures.hpp"

namespace vleader::cli {
namespace {

struct ImportArgs {
  std::string mesh;
  std::string output;
  std::string preview;
  std::string up = "auto";
  std::string name;
  bool allow_uncovered = false;
  ImportOptions options;
  std::vector<std::string> model_paths;  // Gazebo worlds: where model:// URIs are looked up
  bool skip_missing = false;
  double memory_limit_gib = 4.0;
};

// The import's memory budget (docs/import.md "Budgets"): while it runs, the process may take at
// most `gib` GiB of address space beyond what it holds when the import starts, so an allocation
// beyond it fails as std::bad_alloc — refused, exit 2 — rather than the machine swapping or the
// kernel killing the process. The old limit is restored afterwards (the preview figure and
// writing the map are not counted).
class MemoryBudget {
 public:
  MemoryBudget(double gib, const std::string& file) : file_(file), gib_(gib) {
    if (getrlimit(RLIMIT_AS, &old_) != 0) return;
    std::size_t pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const double held = double(pages) * double(sysconf(_SC_PAGESIZE));
    const double limit = held + gib * double(1ull << 30);
    if (old_.rlim_cur != RLIM_INFINITY && limit >= double(old_.rlim_cur)) return;  // a lower limit stays
    rlimit lowered = old_;
    lowered.rlim_cur = rlim_t(limit);
    active_ = setrlimit(RLIMIT_AS, &lowered) == 0;
  }
  ~MemoryBudget() {
    if (active_) setrlimit(RLIMIT_AS, &old_);
  }
  MemoryBudget(const MemoryBudget&) = delete;
  MemoryBudget& operator=(const MemoryBudget&) = delete;

  /// Runs `f`; an allocation that fails inside it is the file's excess over the budget.
  template <class F>
  auto operator()(F f) -> decltype(f()) {
    try {
      return f();
    } catch (const std::bad_alloc&) {
      std::ostringstream s;
      s << "the import needs more memory than its budget of " << gib_
        << " GiB (--memory-limit): simplify or split the mesh, or raise --memory-limit";
      throw InputError({file_, "", 0, 0}, s.str());
    }
  }

 private:
  std::string file_;
  double gib_;
  rlimit old_{};
  bool active_ = false;
};

std::string summary(const ImportResult& r, const std::string& out) {
  std::ostringstream s;
  s << std::setprecision(3);
  const Eigen::Vector3d e = r.map_bounds.max - r.map_bounds.min;
  s << "imported " << r.source_file << " (" << r.source_format << ", unit " << r.unit_scale << " m, "
    << r.up_axis_used << " up): " << r.input_triangles << " triangles, " << r.pieces.size() << " pieces\n";
  s << "  hulls:          " << r.hulls << " pieces\n";
  s << "  decompositions: " << r.decompositions << " pieces -> " << r.decomposition_parts
    << " convex parts\n";
  s << "  slabs:          " << r.slab_pieces << " pieces -> " << r.slabs << " slabs";
  if (r.dropped_floor_patches > 0) s << " (" << r.dropped_floor_patches << " floor/ceiling patches dropped)";
  s << "\n";
  s << "  skipped:        " << r.skipped << " pieces";
  if (r.skipped_triangles > 0) s << ", " << r.skipped_triangles << " triangles";
  s << "\n";
  for (const auto& p : r.pieces)
    if (p.kind == PieceKind::Skipped)
      s << "    piece_" << p.index << " (" << p.triangles << " triangles): " << p.note << "\n";
  if (r.degenerate_triangles > 0) s << "  degenerate triangles dropped: " << r.degenerate_triangles << "\n";
  s << "  coverage: worst uncovered distance " << r.worst_uncovered_distance << " m over "
    << r.coverage_samples << " samples (" << (r.coverage_ok ? "ok" : "FAILED") << ")\n";
  s << "  map: " << r.obstacles.size() << " convex obstacles, extent " << e.x() << " x " << e.y() << " x "
    << e.z() << " m -> " << out << " (" << r.seconds << " s, Nef " << r.nef_seconds << " s CPU)\n";
  return s.str();
}

bool isWorldFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".world" || ext == ".sdf";
}

std::vector<Obstacle> importMeshFile(const ImportArgs& a, const std::string& name, const GlobalOptions& g,
                                     ProgressLine& progress) {
  const ImportResult r = MemoryBudget(a.memory_limit_gib, a.mesh)([&] { return importMesh(a.mesh, a.options); });
  progress.clear();
  for (const auto& w : r.warnings) std::cerr << "vleader: warning: " << w << "\n";
  if (!r.coverage_ok)
    std::cerr << "vleader: WARNING: the map does not cover the mesh (worst gap " << r.worst_uncovered_distance
              << " m): robots may fly through walls\n";
  writeFileAtomically(a.output, mapYaml(r, a.options, name));
  if (g.verbosity > 0) std::cout << summary(r, a.output);
  return r.obstacles;
}

// --model-path first, then GAZEBO_MODEL_PATH's entries (Gazebo's own search path; the CLI reads
// it, the library takes only what it is given).
std::vector<std::string> modelPaths(const ImportArgs& a) {
  std::vector<std::string> paths = a.model_paths;
  if (const char* env = std::getenv("GAZEBO_MODEL_PATH")) {
    std::stringstream ss(env);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) paths.push_back(dir);
  }
  return paths;
}

std::vector<Obstacle> importWorldFile(const ImportArgs& a, const std::string& name, const GlobalOptions& g,
                                      ProgressLine& progress) {
  WorldImportOptions o;
  o.model_paths = modelPaths(a);
  o.skip_missing = a.skip_missing;
  o.mesh = a.options;
  const WorldImportResult r = MemoryBudget(a.memory_limit_gib, a.mesh)([&] { return importWorld(a.mesh, o); });
  progress.clear();
  for (const auto& w : r.warnings) std::cerr << "vleader: warning: " << w << "\n";
  for (const auto& s : r.skipped) std::cerr << "vleader: warning: skipped " << s << "\n";
  writeFileAtomically(a.output, worldMapYaml(r, name));
  const Eigen::Vector3d e = r.map_bounds.max - r.map_bounds.min;
  std::ostringstream s;
  s << std::setprecision(3) << "imported world '" << r.world_name << "' (" << r.source_file << "): " << r.models
    << " models, " << r.collisions << " collisions, " << r.meshes << " meshes -> " << r.obstacles.size()
    << " obstacles, extent " << e.x() << " x " << e.y() << " x " << e.z() << " m, " << r.skipped.size()
    << " skipped -> " << a.output << " (" << r.seconds << " s)\n";
  if (g.verbosity > 0) std::cout << s.str();
  return r.obstacles;
}

VLEADER_COMMAND(
    "import", "Turn a CAD mesh (any assimp format) or a Gazebo world into a map of obstacles", 40,
    [](CLI::App& sub, const GlobalOptions& g) -> std::function<int()> {
      auto a = std::make_shared<ImportArgs>();
      sub.add_option("mesh", a->mesh, "Mesh file (OBJ, STL, PLY, COLLADA, glTF, FBX, ...) or Gazebo world (.world, .sdf)")->required();
      sub.add_option("-o,--output", a->output, "Map file to write (YAML)")->required();
      sub.add_option("--up", a->up,
                     "Up axis of the file: y, z or auto (the file's metadata / format convention)")
          ->check(CLI::IsMember({"y", "z", "auto"}))
          ->capture_default_str();
      sub.add_option("--scale", a->options.scale, "Extra scale after the file's units")
          ->capture_default_str();
      sub.add_option("--preview", a->preview, "Write a preview figure (PNG; SVG or PDF by the extension .svg, .pdf)");
      sub.add_option("--tolerance", a->options.convex_tolerance, "[m] nearly-convex and coverage tolerance")
          ->capture_default_str();
      sub.add_option("--slab-thickness", a->options.slab_thickness,
                     "[m] thickness of slabs around open surfaces")
          ->capture_default_str();
      sub.add_option("--min-size", a->options.min_piece_size,
                     "[m] skip pieces smaller than this (bounding-box diagonal)")
          ->capture_default_str();
      sub.add_flag("--drop-floor", a->options.drop_floor_ceiling,
                   "Drop floors and ceilings spanning the map");
      sub.add_option("--nef-max-faces", a->options.nef_max_faces,
                     "Closed non-convex pieces with more triangles fall back to slabs")
          ->capture_default_str();
      sub.add_option("--nef-time-limit", a->options.nef_time_limit,
                     "[s] total CPU-time budget for Nef decompositions")
          ->capture_default_str();
      sub.add_option("--max-triangles", a->options.max_triangles,
                     "A mesh with more triangles (after loading) is refused before the expensive steps")
          ->capture_default_str();
      sub.add_option("--time-limit", a->options.time_limit,
                     "[s] CPU-time budget of the whole import of a mesh; a mesh that needs more is refused")
          ->capture_default_str();
      sub.add_option("--memory-limit", a->memory_limit_gib,
                     "[GiB] memory budget of the import; a mesh that needs more is refused")
          ->check(CLI::Range(0.0625, 1024.0))
          ->capture_default_str();
      sub.add_flag("--allow-uncovered", a->allow_uncovered,
                   "Write the map even when the coverage check fails (warns loudly)");
      sub.add_option("--name", a->name, "Map name (default: the mesh file's stem)");
      sub.add_option("--model-path", a->model_paths,
                     "Gazebo worlds: a directory of models for model:// URIs (repeatable; then GAZEBO_MODEL_PATH)");
      sub.add_flag("--skip-missing", a->skip_missing,
                   "Gazebo worlds: import without the models and meshes that are not found (listed in the map)");
      return [a, &g]() {
        a->options.up_axis = a->up == "auto" ? 'a' : a->up[0];
        a->options.fail_on_uncovered = !a->allow_uncovered;
        // Refused output paths are bad input before the (long) import, not after it.
        resolveOutputFile(a->output);
        if (!a->preview.empty()) resolveOutputFile(a->preview);
        const std::string name = a->name.empty() ? std::filesystem::path(a->mesh).stem().string() : a->name;
        ProgressLine progress(g);
        if (progress.enabled())
          a->options.on_progress = [&progress](const ImportProgress& p) {
            std::string text = "import: " + std::to_string(p.done);
            if (p.total > 0) text += " of " + std::to_string(p.total);
            progress.show(text + " " + p.stage + " processed, " + std::to_string(p.obstacles) + " obstacles");
          };
        std::vector<Obstacle> obstacles;
        try {
          obstacles = isWorldFile(a->mesh) ? importWorldFile(*a, name, g, progress)
                                           : importMeshFile(*a, name, g, progress);
        } catch (...) {
          progress.clear();  // the error message on a line of its own
          throw;
        }
        a->options.on_progress = nullptr;
        if (!a->preview.empty()) {
          render::PreviewOptions po;
          po.title = name;
          render::renderMapPreview(obstacles, a->preview, po);
          info(g, "preview: " + a->preview);
        }
        return kSuccess;
      };
    });

}  // namespace
}  // namespace vleader::cli
