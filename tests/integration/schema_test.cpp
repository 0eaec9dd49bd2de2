// docs/schemas/{scenario,map}.schema.json against the files and the loader: every shipped
// scenario and map validates, and at every mapping of the formats the keys the schema lists are
// exactly the keys the loader accepts. The loader's answer is read from its own error for an
// unknown key ("expected one of: ..."), so neither side can drift without this test naming the key.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "json_schema.hpp"
#include "scratch.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "yaml_json.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = fs::path(VLEADER_SCENARIOS_DIR).parent_path();
const std::string kProbe = "zz_not_a_key";

test::JsonSchema schema(const std::string& name) {
  std::ifstream in(kRoot / "docs" / "schemas" / name);
  return test::JsonSchema(json::parse(in));
}

std::vector<fs::path> yamlFiles(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string joined(const std::set<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// The keys an object schema lists (through $ref; for oneOf, the union of its object variants).
std::set<std::string> schemaKeys(const test::JsonSchema& sc, const json& node) {
  const json& s = sc.resolve(node);
  std::set<std::string> keys;
  if (s.contains("properties"))
    for (const auto& p : s["properties"].items()) keys.insert(p.key());
  if (s.contains("oneOf"))
    for (const auto& o : s["oneOf"]) {
      const auto more = schemaKeys(sc, o);
      keys.insert(more.begin(), more.end());
    }
  return keys;
}

// The schema of a dotted path ("planner.weights", "formation.followers[]": an array's items).
const json& schemaAt(const test::JsonSchema& sc, const std::string& path) {
  const json* s = &sc.root();
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) {
    const bool items = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
    if (items) part.resize(part.size() - 2);
    s = &sc.resolve(*s);
    if (s->contains("oneOf"))  // the mapping alternative of a value (initial: auto or a mapping)
      for (const auto& o : (*s)["oneOf"])
        if (sc.resolve(o).contains("properties")) s = &sc.resolve(o);
    s = &sc.resolve((*s)["properties"].at(part));
    if (items) s = &sc.resolve((*s)["items"]);
  }
  return *s;
}

// The keys the loader accepts at `node` of `doc`: a probe key is added there and the loader's
// "unknown key" error lists the allowed ones.
std::set<std::string> loaderKeys(YAML::Node doc, YAML::Node node, bool map_file) {
  node[kProbe] = 1;
  std::ostringstream text;
  text << doc;
  const fs::path dir = test::scratchDir("schema_probe");
  const fs::path file = dir / (map_file ? "map.yaml" : "scenario.yaml");
  std::ofstream(file) << text.str();
  node.remove(kProbe);
  std::string message;
  try {
    if (map_file)
      loadMap(file.string());
    else
      loadScenarioFromString(text.str(), "probe.yaml", VLEADER_SCENARIOS_DIR);
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string head = "unknown key '" + kProbe + "' (expected one of: ";
  const auto at = message.find(head);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the loader did not refuse the probe key: " << message;
    return {};
  }
  std::set<std::string> keys;
  std::stringstream list(message.substr(at + head.size(), message.find(')', at + head.size()) - at - head.size()));
  std::string k;
  while (std::getline(list, k, ',')) keys.insert(k.substr(k.find_first_not_of(' ')));
  return keys;
}

void expectSameKeys(const std::set<std::string>& schema_keys, const std::set<std::string>& loader_keys,
                    const std::string& where) {
  std::set<std::string> only_schema, only_loader;
  std::set_difference(schema_keys.begin(), schema_keys.end(), loader_keys.begin(), loader_keys.end(),
                      std::inserter(only_schema, only_schema.end()));
  std::set_difference(loader_keys.begin(), loader_keys.end(), schema_keys.begin(), schema_keys.end(),
                      std::inserter(only_loader, only_loader.end()));
  EXPECT_TRUE(only_loader.empty()) << where << ": the loader accepts keys the schema lacks: " << joined(only_loader);
  EXPECT_TRUE(only_schema.empty()) << where << ": the schema lists keys the loader refuses: " << joined(only_schema);
}

TEST(Schema, EveryShippedScenarioAndMapValidates) {
  const auto scenario = schema("scenario.schema.json"), map = schema("map.schema.json");
  int files = 0;
  for (const fs::path& dir : {kRoot / "scenarios", kRoot / "maps", kRoot / "tests" / "data" / "scenarios"})
    for (const auto& f : yamlFiles(dir)) {
      ASSERT_TRUE(validateFile(f.string()).empty()) << f;  // the loader takes it
      const bool is_map = detectFileKind(f.string()) == VleaderFileKind::Map;
      const auto errors = (is_map ? map : scenario).validate(test::yamlToJson(YAML::LoadFile(f.string())));
      std::string all;
      for (const auto& e : errors) all += "\n  " + e;
      EXPECT_TRUE(errors.empty()) << f << all;
      ++files;
    }
  EXPECT_GE(files, 14);  // 9 scenarios, 5 maps, the test data
}

// The schema refuses what the loader refuses: an unknown key, a wrong type, an obstacle without
// its size, a negative radius (the checks are not vacuous).
TEST(Schema, RefusesWhatTheLoaderRefuses) {
  const auto scenario = schema("scenario.schema.json");
  json base = test::yamlToJson(YAML::LoadFile((kRoot / "scenarios" / "corridor.yaml").string()));
  ASSERT_TRUE(scenario.validate(base).empty());
  for (const auto& [pointer, value] : std::vector<std::pair<std::string, json>>{
           {"/planner/weigths", json(1.0)},
           {"/planner/dt", json("fast")},
           {"/robot_radius", json(-0.1)},
           {"/map/obstacles", json::parse(R"([{"type": "box", "center": [0, 0, 1]}])")},
           {"/format_version", json(0)}}) {
    json bad = base;
    bad[json::json_pointer(pointer)] = value;
    EXPECT_FALSE(scenario.validate(bad).empty()) << pointer;
  }
}

// At every mapping of the scenario format, the schema's keys are the loader's (keys added by
// other parts of the program show up here by name until the schema has them).
TEST(Schema, ScenarioKeysAgreeWithTheLoader) {
  const auto sc = schema("scenario.schema.json");
  // The top level: the loader's exported list, and its answer to an unknown key.
  const std::set<std::string> top(scenarioKeys().begin(), scenarioKeys().end());
  expectSameKeys(schemaKeys(sc, sc.root()), top, "(top)");
  const YAML::Node base = YAML::LoadFile((kRoot / "scenarios" / "statistics.yaml").string());
  const auto probe = [&](const std::string& path, const std::function<YAML::Node(YAML::Node)>& at) {
    YAML::Node doc = YAML::Clone(base);
    expectSameKeys(schemaKeys(sc, schemaAt(sc, path)), loaderKeys(doc, at(doc), false), path);
  };
  probe("", [](YAML::Node d) { return d; });
  for (const char* section : {"map", "start", "goal", "formation", "limits", "planner", "follower", "simulation",
                              "render", "statistics"})
    probe(section, [section](YAML::Node d) {
      if (!d[section]) d[section] = YAML::Node(YAML::NodeType::Map);
      return d[section];
    });
  for (const auto& [section, sub] : std::vector<std::pair<std::string, std::string>>{
           {"planner", "weights"}, {"planner", "rotation_penalty"}, {"follower", "weights"},
           {"statistics", "region"}, {"statistics", "size"}, {"statistics", "near_distance"}})
    probe(section + "." + sub, [section = section, sub = sub](YAML::Node d) {
      if (!d[section][sub]) d[section][sub] = YAML::Node(YAML::NodeType::Map);  // keys are checked first
      return d[section][sub];
    });
  probe("formation.followers[]", [](YAML::Node d) { return d["formation"]["followers"][0]; });
  probe("initial", [](YAML::Node d) {
    d["initial"] = YAML::Load("{type: waypoints, waypoints: [[1, 0, 1.5]]}");
    return d["initial"];
  });
  probe("initial.controls[]", [](YAML::Node d) {
    d["initial"] = YAML::Load("{type: controls, controls: [{vt: 0.5, dt: 1}]}");
    return d["initial"]["controls"][0];
  });
}

// Obstacles: the keys of any obstacle (the loader's first check) are the union of the schema's
// shapes, and each key the schema leaves out of a shape is refused for that shape by the loader.
TEST(Schema, ObstacleKeysAgreeWithTheLoader) {
  const auto sc = schema("scenario.schema.json");
  const json& obstacle = sc.resolve(sc.root()["$defs"]["obstacle"]);
  const YAML::Node base = YAML::LoadFile((kRoot / "scenarios" / "corridor.yaml").string());
  YAML::Node doc = YAML::Clone(base);
  doc["map"] = YAML::Load("{obstacles: [{type: sphere, center: [50, 50, 1], radius: 0.5}]}");
  const std::set<std::string> all = loaderKeys(doc, doc["map"]["obstacles"][0], false);
  expectSameKeys(schemaKeys(sc, obstacle), all, "map.obstacles[]");
  for (const auto& variant : obstacle["oneOf"]) {
    const std::string type = variant["properties"]["type"]["const"];
    for (const auto& key : all) {
      YAML::Node d = YAML::Clone(base);
      d["map"] = YAML::Load("{obstacles: [{type: " + type + "}]}");
      if (key != "type") d["map"]["obstacles"][0][key] = 1;
      std::string message;
      try {
        loadScenarioFromString((std::ostringstream() << d).str(), "probe.yaml", VLEADER_SCENARIOS_DIR);
      } catch (const InputError& e) {
        message = e.what();
      }
      const bool refused = message.find("does not apply to a " + type) != std::string::npos;
      EXPECT_EQ(refused, !variant["properties"].contains(key))
          << type << "." << key << ": schema " << (refused ? "has" : "lacks") << " it, the loader says: " << message;
    }
  }
}

TEST(Schema, MapKeysAgreeWithTheLoader) {
  const auto sc = schema("map.schema.json");
  const std::set<std::string> top(mapKeys().begin(), mapKeys().end());
  expectSameKeys(schemaKeys(sc, sc.root()), top, "(map top)");
  YAML::Node doc = YAML::LoadFile((kRoot / "maps" / "nist_maze_wall_120.yaml").string());
  expectSameKeys(schemaKeys(sc, sc.root()), loaderKeys(doc, doc, true), "(map top, loader)");
}

// A file of a newer format version is refused at its line; the current one is accepted.
TEST(Schema, NewerFormatVersionIsRefusedWithFileAndLine) {
  const std::string corridor = test::readText(kRoot / "scenarios" / "corridor.yaml");
  EXPECT_NO_THROW(loadScenarioFromString("format_version: 1\n" + corridor, "v1.yaml", VLEADER_SCENARIOS_DIR));
  try {
    loadScenarioFromString("format_version: 2\n" + corridor, "v2.yaml", VLEADER_SCENARIOS_DIR);
    FAIL() << "format_version 2 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "v2.yaml");
    EXPECT_EQ(e.where().key_path, "format_version");
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("use a newer vleader"), std::string::npos) << e.what();
  }
  const fs::path dir = test::scratchDir("schema_version");
  std::ofstream(dir / "m.yaml") << "name: m\nformat_version: 3\nobstacles: []\n";
  try {
    loadMap((dir / "m.yaml").string());
    FAIL() << "a map of format_version 3 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().key_path, "format_version");
  }
}

}  // namespace
}  // namespace vleader
