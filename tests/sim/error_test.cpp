// The one error model: every error type maps to the exit code of its kind.
#include "scenario/error.h"

#include <gtest/gtest.h>

#include <new>
#include <system_error>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall {
namespace {

TEST(ErrorModel, InputIsTwoAndEverythingElseIsOne) {
  EXPECT_EQ(exit_code(InputError("x")), kExitInput);
  EXPECT_EQ(exit_code(ScenarioError("x.json: steps: expected an integer")), kExitInput);
  EXPECT_EQ(exit_code(RuntimeError("cannot write x: No space left on device")), kExitRuntime);
  EXPECT_EQ(exit_code(SimulationError("diverged at step 3")), kExitRuntime);
  EXPECT_EQ(exit_code(std::bad_alloc()), kExitRuntime);
  EXPECT_EQ(exit_code(std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again))),
            kExitRuntime);
}

TEST(ErrorModel, TheKindTravelsWithTheBase) {
  try {
    throw ScenarioError("bad");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_STREQ(e.what(), "bad");
  }
  try {
    throw SimulationError("ran away");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::runtime);
  }
}

}  // namespace
}  // namespace polywall
