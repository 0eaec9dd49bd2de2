#include "vleader/common/exit_code.hpp"

#include <exception>
#include <ostream>
#include <string>

#include "vleader/common/input_error.hpp"

namespace vleader {

namespace {
int internalError(std::ostream& err, const std::string& what) {
  err << "vleader: internal error (a bug in vleader, not a problem of your input): " << what << "\n"
      << "vleader: please report it with the command line, the output of `vleader --version` and the "
         "input files (scenario, maps, meshes)\n";
  return kInternalError;
}
}  // namespace

int runCommand(const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const InputError& e) {
    err << "vleader: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    return internalError(err, e.what());
  } catch (...) {
    return internalError(err, "an exception of unknown type");
  }
}

}  // namespace vleader
