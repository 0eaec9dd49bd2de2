#pragma once
// A JSON-Schema validator for the subset docs/schemas/*.schema.json use (draft 2020-12 keywords:
// type, properties, additionalProperties, required, items, minItems, maxItems, minLength, enum,
// const, minimum, maximum, exclusiveMinimum, oneOf, $ref to #/$defs/NAME). Any other keyword
// is an error of the schema, so a schema cannot pass by using a keyword this code ignores.

#include <nlohmann/json.hpp>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace vleader::test {

class JsonSchema {
 public:
  explicit JsonSchema(nlohmann::json schema) : root_(std::move(schema)) {}

  /// Every violation as "path: what" (empty: valid).
  std::vector<std::string> validate(const nlohmann::json& value) const {
    std::vector<std::string> errors;
    check(root_, value, "", errors);
    return errors;
  }

  /// The schema at a `$ref` or the schema itself.
  const nlohmann::json& resolve(const nlohmann::json& s) const {
    if (!s.contains("$ref")) return s;
    const std::string ref = s.at("$ref").get<std::string>();
    const std::string prefix = "#/$defs/";
    if (ref.compare(0, prefix.size(), prefix) != 0) throw std::runtime_error("unsupported $ref " + ref);
    return resolve(root_.at("$defs").at(ref.substr(prefix.size())));
  }

  const nlohmann::json& root() const { return root_; }

 private:
  static bool hasType(const nlohmann::json& v, const std::string& type) {
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "boolean") return v.is_boolean();
    if (type == "number") return v.is_number();
    if (type == "integer") return v.is_number_integer() || (v.is_number_float() && v.get<double>() == std::floor(v.get<double>()));
    if (type == "null") return v.is_null();
    throw std::runtime_error("unsupported type " + type);
  }

  void check(const nlohmann::json& schema, const nlohmann::json& v, const std::string& path,
             std::vector<std::string>& errors) const {
    static const std::set<std::string> known = {
        "$schema", "$id", "$defs", "title", "description", "$ref", "type", "properties", "additionalProperties",
        "required", "items", "minItems", "maxItems", "minLength", "enum", "const", "minimum", "maximum",
        "exclusiveMinimum", "oneOf"};
    for (const auto& item : schema.items())
      if (!known.count(item.key())) throw std::runtime_error("schema keyword '" + item.key() + "' is not supported");
    const std::string at = path.empty() ? "(top)" : path;
    if (schema.contains("$ref")) return check(resolve(schema), v, path, errors);
    if (schema.contains("type") && !hasType(v, schema["type"].get<std::string>()))
      return errors.push_back(at + ": expected " + schema["type"].get<std::string>() + ", got " + v.dump());
    if (schema.contains("const") && v != schema["const"])
      return errors.push_back(at + ": expected " + schema["const"].dump() + ", got " + v.dump());
    if (schema.contains("enum")) {
      bool found = false;
      for (const auto& e : schema["enum"]) found = found || e == v;
      if (!found) return errors.push_back(at + ": " + v.dump() + " is not one of " + schema["enum"].dump());
    }
    if (v.is_number()) {
      const double x = v.get<double>();
      if (schema.contains("minimum") && x < schema["minimum"].get<double>())
        errors.push_back(at + ": " + v.dump() + " is below the minimum " + schema["minimum"].dump());
      if (schema.contains("maximum") && x > schema["maximum"].get<double>())
        errors.push_back(at + ": " + v.dump() + " is above the maximum " + schema["maximum"].dump());
      if (schema.contains("exclusiveMinimum") && !(x > schema["exclusiveMinimum"].get<double>()))
        errors.push_back(at + ": " + v.dump() + " must be greater than " + schema["exclusiveMinimum"].dump());
    }
    if (v.is_string() && schema.contains("minLength") && v.get<std::string>().size() < schema["minLength"].get<std::size_t>())
      errors.push_back(at + ": string shorter than " + schema["minLength"].dump());
    if (v.is_array()) {
      if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>())
        errors.push_back(at + ": fewer than " + schema["minItems"].dump() + " items");
      if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>())
        errors.push_back(at + ": more than " + schema["maxItems"].dump() + " items");
      if (schema.contains("items"))
        for (std::size_t i = 0; i < v.size(); ++i) check(schema["items"], v[i], path + "[" + std::to_string(i) + "]", errors);
    }
    if (v.is_object()) checkObject(schema, v, path, errors);
    if (schema.contains("oneOf")) {
      int matches = 0;
      std::vector<std::string> first;
      for (const auto& option : schema["oneOf"]) {
        std::vector<std::string> e;
        check(option, v, path, e);
        if (e.empty()) ++matches;
        else if (first.empty() || e.size() < first.size()) first = e;
      }
      if (matches != 1)
        errors.push_back(at + ": matches " + std::to_string(matches) + " of the oneOf alternatives" +
                         (first.empty() ? "" : " (closest: " + first.front() + ")"));
    }
  }

  void checkObject(const nlohmann::json& schema, const nlohmann::json& v, const std::string& path,
                   std::vector<std::string>& errors) const {
    const std::string at = path.empty() ? "(top)" : path;
    if (schema.contains("required"))
      for (const auto& r : schema["required"])
        if (!v.contains(r.get<std::string>())) errors.push_back(at + ": missing required key " + r.dump());
    for (const auto& item : v.items()) {
      const std::string child = path.empty() ? item.key() : path + "." + item.key();
      if (schema.contains("properties") && schema["properties"].contains(item.key())) {
        check(schema["properties"][item.key()], item.value(), child, errors);
      } else if (schema.contains("additionalProperties")) {
        const auto& extra = schema["additionalProperties"];
        if (extra.is_boolean() && !extra.get<bool>()) errors.push_back(child + ": key not in the schema");
        else if (extra.is_object()) check(extra, item.value(), child, errors);
      }
    }
  }

  nlohmann::json root_;
};

}  // namespace vleader::test
