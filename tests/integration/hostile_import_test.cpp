// `vleader import` on meshes built to exhaust it (docs/import.md "Budgets"): a reader that builds a
// broken scene, a subdivision surface that multiplies a cube's faces by 4^level, and budgets set
// below what a mesh needs. Each must end in exit code 2 naming the file and the budget, within a
// bounded time, and leave no map behind — never a signal or a hang.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// A unit cube as an AC3D object whose reader evaluates `subdiv level` Catmull-Clark steps: 6 quads
// become 6 * 4^level (level 6: 24 576 quads; level 8: 393 216 quads, 1.6 million vertices).
std::string subdividedCubeAc3d(int level) {
  std::string s =
      "AC3Db\nMATERIAL \"m\" rgb 1 1 1  amb 0.2 0.2 0.2  emis 0 0 0  spec 0.2 0.2 0.2  shi 10  trans 0\n"
      "OBJECT world\nkids 1\nOBJECT poly\nname \"cube\"\nsubdiv " +
      std::to_string(level) + "\nnumvert 8\n";
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) s += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  s += "numsurf 6\n";
  for (const auto& q : quads) {
    s += "SURF 0x20\nmat 0\nrefs 4\n";
    for (int i : q) s += std::to_string(i) + " 0 0\n";
  }
  return s + "kids 0\n";
}

struct Refusal {
  int rc;
  std::string out;
  double seconds;
};

// Wall limit of one import: far above what the budgets allow (a few CPU seconds), so only a
// budget that does not hold reaches it, also on a loaded machine.
constexpr int kWallSeconds = 120;

Refusal import(const fs::path& mesh, const fs::path& map, const std::string& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Refusal r;
  r.rc = runVleader("import " + quoted(mesh) + " -o " + quoted(map) + " " + options, &r.out, kWallSeconds);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void expectRefused(const Refusal& r, const fs::path& mesh, const fs::path& map, const std::string& words) {
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(mesh.string() + ": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(words), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(map)) << "a map was left behind";
}

// assimp 5.2.5's RAW reader builds a scene with an empty node from a file of two groups; the
// loader walked into it and died with SIGSEGV (the corpus' RAW/WithColor.raw, WithTexture.raw).
TEST(HostileImport, AReaderThatBuildsABrokenSceneIsRefusedNotACrash) {
  const fs::path dir = scratchDir("hostile_import_raw");
  const fs::path mesh = fs::path(VLEADER_SHARED_MESHES) / "bad" / "two_groups.raw";
  const Refusal r = import(mesh, dir / "map.yaml", "");
  expectRefused(r, mesh, dir / "map.yaml", "invalid scene");
}

// AC3D's sample_subdiv.ac (2.7 KB) ran past 300 s even with --nef-time-limit 1: the reader's
// subdivision made a quarter of a million triangles and the pipeline's work grows faster than
// that. The triangle limit refuses such a scene before any expensive step.
TEST(HostileImport, ASubdivisionSurfaceBeyondTheTriangleLimitIsRefusedAtOnce) {
  const fs::path dir = scratchDir("hostile_import_subdiv");
  const fs::path mesh = dir / "cube.ac";
  writeText(mesh, subdividedCubeAc3d(6));  // 49 152 triangles
  const Refusal r = import(mesh, dir / "map.yaml", "--max-triangles 40000");
  expectRefused(r, mesh, dir / "map.yaml", "49152 triangles");
  EXPECT_NE(r.out.find("--max-triangles"), std::string::npos) << r.out;
}

// Under the triangle limit, the whole-file CPU budget ends the import: the same cube is nearly
// convex, and testing that against 49 152 triangles takes minutes.
TEST(HostileImport, ADenseMeshStopsAtItsCpuBudget) {
  const fs::path dir = scratchDir("hostile_import_cpu");
  const fs::path mesh = dir / "cube.ac";
  writeText(mesh, subdividedCubeAc3d(6));
  const Refusal r = import(mesh, dir / "map.yaml", "--time-limit 1");
  expectRefused(r, mesh, dir / "map.yaml", "CPU-time budget of 1 s (--time-limit)");
  EXPECT_LT(r.seconds, kWallSeconds) << r.out;
}

// Level 8 takes the reader about 250 MB: a 64 MiB memory budget refuses it as bad input (exit 2,
// the budget named) instead of an internal error or a process the kernel kills.
TEST(HostileImport, AMeshNeedingMoreThanTheMemoryBudgetIsRefused) {
  const fs::path dir = scratchDir("hostile_import_memory");
  const fs::path mesh = dir / "cube.ac";
  writeText(mesh, subdividedCubeAc3d(8));
  const Refusal r = import(mesh, dir / "map.yaml", "--memory-limit 0.0625");
  expectRefused(r, mesh, dir / "map.yaml", "more memory than its budget of 0.0625 GiB (--memory-limit)");
}

TEST(HostileImport, BudgetsOutOfRangeAreRefused) {
  const fs::path dir = scratchDir("hostile_import_options");
  const fs::path mesh = fs::path(VLEADER_SHARED_MESHES) / "box_1x2x3.stl";
  for (const std::string bad : {"--time-limit 0", "--time-limit nan", "--max-triangles 0", "--memory-limit 0"}) {
    std::string out;
    EXPECT_EQ(runVleader("import " + quoted(mesh) + " -o " + quoted(dir / "map.yaml") + " " + bad, &out), 2)
        << bad << "\n" << out;
    EXPECT_FALSE(fs::exists(dir / "map.yaml")) << bad;
  }
  // The box imports within the defaults.
  std::string out;
  EXPECT_EQ(runVleader("import " + quoted(mesh) + " -o " + quoted(dir / "map.yaml"), &out), 0) << out;
}

}  // namespace
}  // namespace vleader::test
