// The app's tilt (app/tilt_control.h): the tilt as a vector, and what a tablet's
// accelerometer reading means for the card.
#include "app/tilt_control.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wp {
namespace {

TEST(TiltControl, TheVectorIsTheAngleTowardsDownhill) {
  Params p;
  p = withTiltVector(p, Vec2(0, 30));
  EXPECT_EQ(p.tilt, 30);
  EXPECT_EQ(p.tiltDirection, 90);
  p = withTiltVector(p, Vec2(-20, 0));
  EXPECT_EQ(p.tilt, 20);
  EXPECT_EQ(p.tiltDirection, 180);
  p = withTiltVector(p, Vec2(3, -4) * 100);
  EXPECT_EQ(p.tilt, kMaxTilt) << "cut to the steepest";
  EXPECT_NEAR(p.tiltDirection, 360 - 53.1, 0.05);
  const Vec2 v = tiltVector(p);
  EXPECT_NEAR(v.norm(), kMaxTilt, 1e-9);
  p = withTiltVector(p, Vec2::Zero());
  EXPECT_EQ(p.tilt, 0);
  EXPECT_NEAR(p.tiltDirection, 306.9, 1e-9) << "flat keeps its direction";
  EXPECT_TRUE(validate(withTiltVector(Params{}, Vec2(1e300, -1e300))).empty());
}

// A tablet lying flat reads gravity out of its screen: a flat card. Its bottom edge
// lowered 30°, gravity reads towards the top of the screen: the water runs down it (+y on
// the canvas); its right edge lowered, to the right (+x).
TEST(TiltControl, AnAccelerometerReadingTiltsTheCardAsTheDeviceIsHeld) {
  const double g = 9.81, s = std::sin(30 * kPi / 180), c = std::cos(30 * kPi / 180);
  EXPECT_EQ(tiltOfGravity(0, 0, g), Vec2::Zero());
  const Vec2 down = tiltOfGravity(0, g * s, g * c);
  EXPECT_NEAR(down.x(), 0, 1e-9);
  EXPECT_NEAR(down.y(), 30, 1e-9);
  const Vec2 right = tiltOfGravity(-g * s, 0, g * c);
  EXPECT_NEAR(right.x(), 30, 1e-9);
  EXPECT_NEAR(right.y(), 0, 1e-9);
  EXPECT_NEAR(tiltOfGravity(0, g, 0).norm(), kMaxTilt, 1e-9) << "held upright: the steepest";
  EXPECT_EQ(tiltOfGravity(NAN, 1, 1), Vec2::Zero());
}

}  // namespace
}  // namespace wp
