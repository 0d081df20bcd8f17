// The shared pass loop counts a pass by whether it finished, not by whether
// an interrupt arrived after it: the EXR's phosphor:spp is the true count.
#include <gtest/gtest.h>

#include "integrators/render_passes.h"

namespace phosphor {
namespace {

struct ClearInterrupt {
  ~ClearInterrupt() { interruptRequested() = false; }
};

RenderOutcome outcomeOfOnePixel() { return RenderOutcome{Film(1, 1, {"Y"})}; }

TEST(RenderPasses, APassInterruptedAfterItsLastItemCounts) {
  ClearInterrupt clear;
  RenderOutcome outcome = outcomeOfOnePixel();
  int rendered = 0;
  runPasses(RenderBudget{5}, false, 1, outcome, [&](int pass) {
    ++rendered;
    if (pass == 2) interruptRequested() = true;  // after every item of pass 2
    return true;
  });
  EXPECT_EQ(rendered, 3);
  EXPECT_EQ(outcome.passes, 3);
  EXPECT_TRUE(outcome.interrupted);
}

TEST(RenderPasses, APassCutShortDoesNotCount) {
  ClearInterrupt clear;
  RenderOutcome outcome = outcomeOfOnePixel();
  runPasses(RenderBudget{5}, false, 1, outcome, [&](int pass) {
    if (pass < 2) return true;
    interruptRequested() = true;
    return false;  // some items skipped
  });
  EXPECT_EQ(outcome.passes, 2);
  EXPECT_TRUE(outcome.interrupted);
}

TEST(RenderPasses, AnUninterruptedRenderRunsTheBudget) {
  RenderOutcome outcome = outcomeOfOnePixel();
  runPasses(RenderBudget{4}, false, 1, outcome, [](int) { return true; });
  EXPECT_EQ(outcome.passes, 4);
  EXPECT_FALSE(outcome.interrupted);
}

}  // namespace
}  // namespace phosphor
