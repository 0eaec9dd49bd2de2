#include "json_reader.hpp"

#include <algorithm>
#include <cmath>

#include "csv_table.hpp"
#include "vleader/common/atomic_file.hpp"

namespace vleader::results_detail {

json parseJsonFile(const std::string& path) {
  const std::string text = readFile(path, kMaxLargeInputBytes);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line number.
    const std::size_t off = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(off), '\n'));
    std::string what = e.what();
    const auto pos = what.find("parse error");
    results_detail::fail(path, line, "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
}

json parseJsonObjectFile(const std::string& path, const std::string& what) {
  json j = parseJsonFile(path);
  if (!j.is_object()) results_detail::fail(path, 0, what);
  return j;
}

std::string childKey(const std::string& key, const std::string& name) {
  return key.empty() ? name : key + "." + name;
}

void JsonReader::fail(const std::string& what, const std::string& key) const {
  results_detail::fail(file, 0, what, key);
}

const json& JsonReader::member(const json& obj, const std::string& name, const std::string& key) const {
  if (!obj.is_object()) fail("expected an object", key);
  const auto it = obj.find(name);
  if (it == obj.end()) fail("missing key '" + name + "'", key);
  return *it;
}

const json* JsonReader::optional(const json& obj, const std::string& name) const {
  const auto it = obj.find(name);
  return it == obj.end() || it->is_null() ? nullptr : &*it;
}

double JsonReader::number(const json& j, const std::string& key) const {
  if (!j.is_number()) fail("expected a number", key);
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail("value is not finite", key);
  return v;
}

long long JsonReader::integer(const json& j, const std::string& key) const {
  if (!j.is_number_integer()) fail("expected an integer", key);
  return j.get<long long>();
}

bool JsonReader::boolean(const json& j, const std::string& key) const {
  if (!j.is_boolean()) fail("expected true or false", key);
  return j.get<bool>();
}

std::string JsonReader::string(const json& j, const std::string& key) const {
  if (!j.is_string()) fail("expected a string", key);
  return j.get<std::string>();
}

Eigen::Vector3d JsonReader::vec3(const json& j, const std::string& key) const {
  if (!j.is_array() || j.size() != 3) fail("expected [x, y, z]", key);
  return {number(j[0], key + "[0]"), number(j[1], key + "[1]"), number(j[2], key + "[2]")};
}

void writeJsonFile(const std::string& path, const json& j) { writeFileAtomically(path, j.dump(2) + "\n"); }

}  // namespace vleader::results_detail
