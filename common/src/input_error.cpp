#include "vleader/common/input_error.hpp"

namespace vleader {

std::string formatInputError(const InputLocation& where, const std::string& problem) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) {
      out += ":" + std::to_string(where.line);
      if (where.column > 0) out += ":" + std::to_string(where.column);
    }
    out += ": ";
  }
  if (!where.key_path.empty()) out += where.key_path + ": ";
  out += problem;
  return out;
}

InputError::InputError(InputLocation where, std::string what)
    : std::runtime_error(formatInputError(where, what)), where_(std::move(where)), problem_(std::move(what)) {}

}  // namespace vleader
