// SOFTGFX_DCHECK: in a build with the check on, a false condition prints the file, line, message
// and condition and aborts, and a true one passes; with it off, the condition is never evaluated.
#include <softgfx/util/check.h>

#include <gtest/gtest.h>

namespace softgfx {
namespace {

#if SOFTGFX_DCHECK_IS_ON

TEST(DCheckDeathTest, AFalseConditionNamesFileLineMessageAndConditionThenAborts) {
  const int index = 3, size = 2;
  EXPECT_DEATH(SOFTGFX_DCHECK(index < size, "index past the table"),
               "softgfx: internal error: .*check_test\\.cpp:[0-9]+: index past the table \\(index < size\\)");
}

TEST(DCheck, ATrueConditionIsEvaluatedOnceAndPasses) {
  int evaluations = 0;
  SOFTGFX_DCHECK(++evaluations == 1, "evaluated once");
  EXPECT_EQ(evaluations, 1);
}

#else

TEST(DCheck, OffTheConditionIsNotEvaluated) {
  int evaluations = 0;
  SOFTGFX_DCHECK(++evaluations == 1, "never evaluated");
  SOFTGFX_DCHECK(++evaluations < 0, "not even when false");
  EXPECT_EQ(evaluations, 0);
}

#endif

}  // namespace
}  // namespace softgfx
