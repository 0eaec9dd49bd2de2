// Every command ends through runCommand: bad input is exit 2, anything else a bug (exit 3).

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "vleader/common/exit_code.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader {
namespace {

TEST(ExitCode, ReturnedCodesPassThrough) {
  std::ostringstream err;
  EXPECT_EQ(runCommand([] { return int(kSuccess); }, err), 0);
  EXPECT_EQ(runCommand([] { return int(kFlightFailed); }, err), 1);
  EXPECT_TRUE(err.str().empty());
}

TEST(ExitCode, InputErrorIsBadInput) {
  std::ostringstream err;
  EXPECT_EQ(runCommand([]() -> int { throw InputError({"a.yaml", "goal", 3, 0}, "bad"); }, err), 2);
  EXPECT_EQ(err.str(), "vleader: error: a.yaml:3: goal: bad\n");
}

// Every std::exception used to leave main as exit 2, so a bug read as "bad input".
TEST(ExitCode, OtherExceptionsAreInternalErrors) {
  std::ostringstream err;
  EXPECT_EQ(runCommand([]() -> int { throw std::invalid_argument("distance query: NaN"); }, err), 3);
  EXPECT_NE(err.str().find("internal error"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("distance query: NaN"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("please report"), std::string::npos) << err.str();
  std::ostringstream err2;
  EXPECT_EQ(runCommand([]() -> int { throw 42; }, err2), 3);
  EXPECT_NE(err2.str().find("internal error"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace vleader
