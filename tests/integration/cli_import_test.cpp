// `vleader import`: exit codes and outputs of the command line (docs/import.md).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const std::string kMeshes = std::string(VLEADER_TEST_DATA) + "/meshes/";

int run(const std::string& args, std::string* err = nullptr) {
  const fs::path log =
      fs::temp_directory_path() / ("vleader_import_test_" + std::to_string(::getpid()) + ".log");
  const int status =
      std::system((std::string(VLEADER_BINARY) + " " + args + " >/dev/null 2>" + log.string()).c_str());
  if (err) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliImport, WritesAMapFileAndPreview) {
  const fs::path dir = fs::temp_directory_path() / ("vleader_import_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string map = (dir / "maze.yaml").string(), png = (dir / "maze.png").string();
  ASSERT_EQ(run("import " + kMeshes + "nist_maze_wall_240.dae -o " + map + " --preview " + png), 0);
  EXPECT_TRUE(fs::exists(map));
  EXPECT_TRUE(fs::exists(png));
  EXPECT_EQ(run("validate " + map), 0);
  fs::remove_all(dir);
}

TEST(CliImport, BadMeshesExitTwoWithAMessageAndNoOutput) {
  const fs::path out = fs::temp_directory_path() / ("vleader_bad_" + std::to_string(::getpid()) + ".yaml");
  for (const char* f : {"bad/empty.stl", "bad/truncated.dae", "bad/not_a_mesh.obj", "bad/degenerate.obj",
                        "no_such_file.obj"}) {
    std::string err;
    EXPECT_EQ(run("import " + kMeshes + f + " -o " + out.string(), &err), 2) << f;
    EXPECT_NE(err.find(f), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_FALSE(fs::exists(out)) << f;
  }
}

}  // namespace
