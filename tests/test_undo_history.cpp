// The undo history (app/undo_history.h): how many steps it keeps and its memory cap.
#include "app/undo_history.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace wp {
namespace {

TEST(UndoHistory, KeepsAHundredStepsAndCapsMemory) {
  UndoHistory h;
  for (int i = 0; i < 120; ++i)
    h.record(Snapshot{test::makeWater({{double(i), 0, 0}}), Params{}, 0, 0, {}});
  EXPECT_EQ(h.undoCount(), 100u);
  Snapshot s;
  ASSERT_TRUE(h.undo(Snapshot{}, s));
  EXPECT_EQ(s.water.position[0].x(), 119);

  UndoLimits tight;
  tight.maxBytes = 10 * (sizeof(Snapshot) + 1000 * (sizeof(Vec2) + sizeof(RegionId)));
  UndoHistory capped(tight);
  for (int i = 0; i < 30; ++i)
    capped.record(Snapshot{test::randomWater(1000, 10, 10, i), Params{}, 0, 0, {}});
  EXPECT_LE(capped.bytes(), tight.maxBytes);
  EXPECT_EQ(capped.undoCount(), 10u);
}

}  // namespace
}  // namespace wp
