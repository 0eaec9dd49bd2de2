#pragma once
// The one exception type for bad input: what is wrong and where.
// Outcomes of planning are values (status enums), never exceptions.

#include <stdexcept>
#include <string>

namespace vleader {

/// Where in an input file a problem is. Any part may be empty / unknown.
struct InputLocation {
  std::string file;      ///< path as given by the user
  std::string key_path;  ///< e.g. "formation.followers[2].p"
  int line = 0;          ///< 1-based; 0 when unknown
  int column = 0;        ///< 1-based; 0 when unknown
};

/// Bad input: malformed files, unknown keys, values out of range, missing files.
/// The CLI maps it to exit code 2 and prints `message()` on one line.
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, std::string what);
  const InputLocation& where() const { return where_; }
  /// The bare problem without the location prefix.
  const std::string& problem() const { return problem_; }

 private:
  InputLocation where_;
  std::string problem_;
};

/// "file:line:col: key.path: problem" with the parts that are known.
std::string formatInputError(const InputLocation& where, const std::string& problem);

}  // namespace vleader
