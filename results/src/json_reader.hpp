#pragma once
// Reading the JSON result files (scene.json, events.json, metrics.json, batch.json): typed member
// access whose errors name the file and the key path ("events[3].center[1]"), and parse errors
// with the line. JSON has no line numbers after parsing, so key errors carry line 0.

#include <nlohmann/json.hpp>
#include <string>

#include <Eigen/Core>

namespace vleader::results_detail {

using nlohmann::json;

json parseJsonFile(const std::string& path);
/// The same for a file that must hold an object; `what` is said when it does not.
json parseJsonObjectFile(const std::string& path, const std::string& what = "expected a JSON object");

/// A child key path: key + "." + name, or name at the top.
std::string childKey(const std::string& key, const std::string& name);

struct JsonReader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& what, const std::string& key) const;
  const json& member(const json& obj, const std::string& name, const std::string& key) const;
  const json* optional(const json& obj, const std::string& name) const;  ///< null or absent: nullptr
  double number(const json& j, const std::string& key) const;
  long long integer(const json& j, const std::string& key) const;
  bool boolean(const json& j, const std::string& key) const;
  std::string string(const json& j, const std::string& key) const;
  Eigen::Vector3d vec3(const json& j, const std::string& key) const;

  // The same for member `name` of `obj` at `key`.
  double number(const json& obj, const std::string& name, const std::string& key) const {
    return number(member(obj, name, key), childKey(key, name));
  }
  long long integer(const json& obj, const std::string& name, const std::string& key) const {
    return integer(member(obj, name, key), childKey(key, name));
  }
  bool boolean(const json& obj, const std::string& name, const std::string& key) const {
    return boolean(member(obj, name, key), childKey(key, name));
  }
  std::string string(const json& obj, const std::string& name, const std::string& key) const {
    return string(member(obj, name, key), childKey(key, name));
  }
  Eigen::Vector3d vec3(const json& obj, const std::string& name, const std::string& key) const {
    return vec3(member(obj, name, key), childKey(key, name));
  }
};

inline json toJson(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

/// The files' layout: two-space indentation and a final newline.
void writeJsonFile(const std::string& path, const json& j);

}  // namespace vleader::results_detail
