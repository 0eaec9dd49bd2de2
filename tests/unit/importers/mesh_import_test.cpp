// Mesh import: the shipped CAD meshes, the pieces' three paths (hull, Nef decomposition, slabs),
// the coverage check and every bad-mesh error.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "vleader/common/sha256.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/importers/mesh_import.hpp"

namespace vleader {
namespace {

const std::string kMeshes = std::string(VLEADER_TEST_DATA) + "/meshes/";

ImportOptions zUp() {
  ImportOptions o;
  o.up_axis = 'z';  // the hand-made OBJ test files are Z up (OBJ's own convention is Y up)
  return o;
}

Eigen::Vector3d extent(const ImportResult& r) { return r.map_bounds.max - r.map_bounds.min; }

void expectCovered(const ImportResult& r, double tol) {
  EXPECT_TRUE(r.coverage_ok);
  EXPECT_LE(r.worst_uncovered_distance, tol);
  EXPECT_GT(r.coverage_samples, 0u);
}

TEST(MeshImport, OfficeIsInMetresAndCovered) {
  const ImportResult r = importMesh(kMeshes + "osrf_first_office.dae");
  const Eigen::Vector3d e = extent(r);
  // The file is in inches (<unit meter="0.0254">): tens of metres, not thousands of inches.
  EXPECT_GT(e.x(), 10.0);
  EXPECT_LT(e.x(), 60.0);
  EXPECT_GT(e.y(), 10.0);
  EXPECT_LT(e.y(), 60.0);
  EXPECT_GT(e.z(), 2.0);  // Z up: the walls stand upright
  EXPECT_LT(e.z(), 10.0);
  EXPECT_DOUBLE_EQ(r.unit_scale, 0.0254);
  EXPECT_EQ(r.up_axis_used, 'z');
  EXPECT_GT(r.obstacles.size(), 50u);
  EXPECT_EQ(r.hulls + r.decompositions + r.slab_pieces + r.skipped, r.pieces.size());
  EXPECT_GT(r.hulls, 0u);
  EXPECT_GT(r.decompositions, 0u);
  EXPECT_GT(r.slab_pieces, 0u);
  expectCovered(r, 0.05);
  EXPECT_EQ(r.source_sha256.size(), 64u);
  for (const auto& o : r.obstacles) {
    EXPECT_EQ(o.shape, ObstacleShape::Convex);
    EXPECT_GE(o.points.size(), 4u);
  }
}

TEST(MeshImport, MazeWallsAreOneThinBoxEach) {
  for (const char* f : {"nist_maze_wall_120.dae", "nist_maze_wall_240.dae"}) {
    const ImportResult r = importMesh(kMeshes + f);
    ASSERT_EQ(r.obstacles.size(), 1u) << f;
    EXPECT_EQ(r.hulls, 1u);
    const Eigen::Vector3d e = extent(r);
    EXPECT_NEAR(e.x(), 1.2, 1e-3) << f;  // node transform (scale 0.59, rotation) applied
    EXPECT_LT(e.y(), 0.05) << f;
    EXPECT_NEAR(e.z(), std::string(f).find("240") != std::string::npos ? 2.4 : 1.2, 1e-3) << f;
    expectCovered(r, 0.05);
  }
}

TEST(MeshImport, HouseWallInCentimetres) {
  const ImportResult r = importMesh(kMeshes + "aws_house_wall_b.dae");
  const Eigen::Vector3d e = extent(r);
  EXPECT_NEAR(r.unit_scale, 0.01, 1e-12);
  EXPECT_GT(e.x(), 15.0);
  EXPECT_LT(e.x(), 25.0);
  EXPECT_NEAR(r.mesh_bounds.max.z() - r.mesh_bounds.min.z(), 3.0, 0.01);
  EXPECT_GT(r.slab_pieces, 0u);  // open wall surfaces
  expectCovered(r, 0.05);
}

TEST(MeshImport, ScaleAndUpAxisOptions) {
  ImportOptions o;
  o.scale = 2.0;
  const ImportResult r = importMesh(kMeshes + "nist_maze_wall_240.dae", o);
  EXPECT_NEAR(extent(r).z(), 4.8, 2e-3);
  o.scale = 1.0;
  o.up_axis = 'y';  // read the Z-up file as Y up: its height now lies along -y
  const ImportResult ry = importMesh(kMeshes + "nist_maze_wall_240.dae", o);
  EXPECT_NEAR(extent(ry).y(), 2.4, 1e-3);
  EXPECT_LT(extent(ry).z(), 0.05);
}

TEST(MeshImport, ClosedBoxBecomesItsHull) {
  const ImportResult r = importMesh(kMeshes + "box_1x2x3.stl");
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.hulls, 1u);
  EXPECT_EQ(r.obstacles[0].points.size(), 8u);
  EXPECT_NEAR(extent(r).z(), 3.0, 1e-9);
}

TEST(MeshImport, LBlockDecomposesIntoConvexPartsCoveringIt) {
  const ImportResult r = importMesh(kMeshes + "l_block.obj", zUp());
  EXPECT_EQ(r.decompositions, 1u);
  EXPECT_EQ(r.hulls, 0u);
  ASSERT_GE(r.obstacles.size(), 2u);
  expectCovered(r, 1e-6);
  // The notch (1..2, 1..2) stays free: its centre is outside every part.
  const std::vector<Eigen::Vector3d> notch{{1.5, 1.5, 0.5}};
  EXPECT_GT(worstUncoveredDistance(notch, r.obstacles), 0.4);
  // And the block itself is inside.
  const std::vector<Eigen::Vector3d> inside{{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {0.5, 1.5, 0.5}};
  EXPECT_EQ(worstUncoveredDistance(inside, r.obstacles), 0.0);
}

TEST(MeshImport, OpenWallBecomesSlabs) {
  const ImportResult r = importMesh(kMeshes + "open_wall.obj", zUp());
  EXPECT_EQ(r.slab_pieces, 1u);
  EXPECT_EQ(r.slabs, 2u);  // one per wall plane; the corner between them is not filled
  expectCovered(r, 1e-9);
  const std::vector<Eigen::Vector3d> corner{{1.0, 1.0, 1.0}};
  EXPECT_GT(worstUncoveredDistance(corner, r.obstacles), 0.9);
}

TEST(MeshImport, MinSizeAndFloorDropping) {
  // A 10 x 10 m floor, a small 0.1 m cube and a 1 x 1 x 2 m box on the floor's edge.
  std::vector<Eigen::Vector3d> v{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  std::vector<std::array<int, 3>> t{{0, 1, 2}, {0, 2, 3}};
  auto addBox = [&](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    const int b = int(v.size());
    for (int i = 0; i < 8; ++i)
      v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& q : f) t.push_back({b + q[0], b + q[1], b + q[2]});
  };
  addBox({5, 5, 1}, {5.1, 5.1, 1.1});
  addBox({0, 0, 0.5}, {1, 1, 2.5});
  ImportOptions o;
  const ImportResult all = importTriangles(v, t, o);
  EXPECT_EQ(all.skipped, 0u);
  EXPECT_EQ(all.obstacles.size(), 3u);
  o.min_piece_size = 0.5;
  o.drop_floor_ceiling = true;
  const ImportResult some = importTriangles(v, t, o);
  EXPECT_EQ(some.skipped, 2u);
  EXPECT_EQ(some.obstacles.size(), 1u);
  std::string notes;
  for (const auto& p : some.pieces) notes += p.note + ";";
  EXPECT_NE(notes.find("minimum size"), std::string::npos) << notes;
  EXPECT_NE(notes.find("floor"), std::string::npos) << notes;
}

TEST(MeshImport, CoverageCheckFindsAGap) {
  const std::vector<Obstacle> none_near{[] {
    Obstacle o;
    o.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    return o;
  }()};
  Eigen::Vector3d worst;
  const double d = worstUncoveredDistance({{0.1, 0.1, 0.1}, {3, 0, 0}}, none_near, &worst);
  EXPECT_NEAR(d, 2.0, 1e-12);
  EXPECT_EQ(worst, Eigen::Vector3d(3, 0, 0));
}

TEST(MeshImport, MapYamlRecordsSourceOptionsAndObstacles) {
  ImportOptions o = zUp();
  const ImportResult r = importMesh(kMeshes + "l_block.obj", o);
  const std::string y = mapYaml(r, o, "l_block");
  for (const char* key : {"name: \"l_block\"", "description:", "source:", "  file: \"l_block.obj\"",
                          "  sha256: ", "  format: \"obj\"", "options:", "  up: z",
                          "  tolerance: ", "  slab_thickness: ", "  min_size: ", "  drop_floor: false",
                          "obstacles:", "type: convex", "vertices: [["})
    EXPECT_NE(y.find(key), std::string::npos) << key << "\n" << y;
}

TEST(MeshImport, Sha256KnownAnswers) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

// --- bad input: each is an InputError naming the file with a clear reason -------------------

void expectInputError(const std::string& path, const std::string& fragment, const ImportOptions& o = {}) {
  try {
    importMesh(path, o);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

TEST(MeshImportErrors, NonexistentPath) { expectInputError(kMeshes + "no_such_file.dae", "does not exist"); }
TEST(MeshImportErrors, EmptyFile) { expectInputError(kMeshes + "bad/empty.stl", "empty"); }
TEST(MeshImportErrors, TruncatedFile) { expectInputError(kMeshes + "bad/truncated.dae", "truncated"); }
TEST(MeshImportErrors, TextFileWithMeshExtension) {
  expectInputError(kMeshes + "bad/not_a_mesh.obj", "no triangle meshes");
}
TEST(MeshImportErrors, OnlyDegenerateTriangles) {
  expectInputError(kMeshes + "bad/degenerate.obj", "degenerate");
}
TEST(MeshImportErrors, AbsurdSize) {
  ImportOptions o;
  o.scale = 1e5;  // 240 km tall maze wall
  expectInputError(kMeshes + "nist_maze_wall_240.dae", "limit 10000 m", o);
}
TEST(MeshImportErrors, InvalidOptions) {
  ImportOptions o;
  o.slab_thickness = -1.0;
  expectInputError(kMeshes + "nist_maze_wall_240.dae", "slab thickness", o);
  o = {};
  o.scale = std::nan("");
  expectInputError(kMeshes + "nist_maze_wall_240.dae", "scale", o);
}
TEST(MeshImportErrors, Directory) { expectInputError(kMeshes + "bad", "not a regular file"); }

}  // namespace
}  // namespace vleader

namespace vleader {
namespace {

// A building read with the wrong up axis stands on its side: the office (a Z-up COLLADA file,
// 26 × 18 × 5.7 m) read as Y up is 18 m tall on a 26 × 5.7 m footprint, and the import says so,
// naming the flag; read as the file says, it does not.
TEST(UpAxisWarning, ABuildingOnItsSideIsReported) {
  const std::string office = std::string(VLEADER_TEST_DATA) + "/meshes/osrf_first_office.dae";
  const auto warned = [](const ImportResult& r) {
    for (const auto& w : r.warnings)
      if (w.find("wrong up axis") != std::string::npos && w.find("--up z") != std::string::npos) return true;
    return false;
  };
  ImportOptions o;
  o.fail_on_uncovered = false;
  EXPECT_FALSE(warned(importMesh(office, o)));
  o.up_axis = 'y';
  EXPECT_TRUE(warned(importMesh(office, o)));
}

// `--up auto` decides from the geometry, not from the header alone: an OBJ (Y up by its format's
// convention) whose coordinates are a Z-up building of 20 x 15 x 3 m stands 15 m tall on a 20 x 3 m
// footprint when read as Y up; auto reads it as Z up instead and says so, naming the flag that
// keeps the convention; an explicit --up y keeps it (and warns that it stands on its side).
TEST(UpAxisWarning, AutoReadsABuildingOnItsSideTheOtherWayUp) {
  const std::string obj = (std::filesystem::temp_directory_path() /
                           ("vleader_up_axis_" + std::to_string(::getpid()) + ".obj")).string();
  {
    std::ofstream f(obj);
    for (int i = 0; i < 8; ++i) f << "v " << (i & 1 ? 20 : 0) << " " << (i & 2 ? 15 : 0) << " " << (i & 4 ? 3 : 0) << "\n";
    // The 12 triangles of the box (1-based), outward.
    f << "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
  }
  const auto has = [](const ImportResult& r, const std::string& text) {
    for (const auto& w : r.warnings)
      if (w.find(text) != std::string::npos) return true;
    return false;
  };
  ImportOptions o;
  o.fail_on_uncovered = false;
  const ImportResult automatic = importMesh(obj, o);
  EXPECT_EQ(automatic.up_axis_used, 'z');
  EXPECT_NEAR(extent(automatic).z(), 3.0, 1e-9);
  EXPECT_NEAR(extent(automatic).y(), 15.0, 1e-9);
  EXPECT_TRUE(has(automatic, "read as z up instead")) << (automatic.warnings.empty() ? "" : automatic.warnings[0]);
  EXPECT_TRUE(has(automatic, "--up y"));
  o.up_axis = 'y';
  const ImportResult as_y = importMesh(obj, o);
  EXPECT_NEAR(extent(as_y).z(), 15.0, 1e-9);
  EXPECT_TRUE(has(as_y, "wrong up axis"));
  std::filesystem::remove(obj);
}

}  // namespace
}  // namespace vleader
