#include "sim/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace wp {
namespace {

TEST(Params, DefaultsAreValid) {
  EXPECT_EQ(validate(Params{}), "");
  EXPECT_DOUBLE_EQ(springFactor(Params{}), 0.1);
}

struct BrokenCase {
  double Params::*member;
  double value;
  const char* mustMention;
};

TEST(Params, EachBrokenRelationIsNamed) {
  const BrokenCase cases[] = {
      {&Params::firstActionDistance, 6.0, "d1 > d2 > L1 > L2 > 0"},  // d1 = d2
      {&Params::firstActionDistance, 5.0,
       "first_action_distance (d1) = 5 is not greater than second_action_distance (d2)"},
      {&Params::secondActionDistance, 4.0,
       "second_action_distance (d2) = 4 is not greater than first_rest_distance (L1)"},
      {&Params::firstRestDistance, 3.0,
       "first_rest_distance (L1) = 3 is not greater than second_rest_distance (L2)"},
      {&Params::secondRestDistance, 0.0, "second_rest_distance (L2) = 0 is not greater than 0"},
      {&Params::secondRestDistance, -1.0, "is not greater than 0"},
      {&Params::stiffness, 0.0, "stiffness (k) = 0 must be greater than 0"},
      {&Params::interval, -0.1, "interval (dt) = -0.1 must be greater than 0"},
      {&Params::particleRadius, 0.0, "particle_radius (rp) = 0 must be greater than 0"},
      {&Params::stiffness, 60.0, "k*dt^2 must be at most 0.5"},
      {&Params::interval, std::numeric_limits<double>::quiet_NaN(),
       "interval (dt) = nan is not a finite number"},
      {&Params::firstActionDistance, std::numeric_limits<double>::infinity(),
       "not a finite number"},
  };
  for (const BrokenCase& c : cases) {
    Params p;
    p.*c.member = c.value;
    const std::string message = validate(p);
    EXPECT_NE(message.find(c.mustMention), std::string::npos) << "got: " << message;
  }
}

TEST(Params, SpringFactorAtTheLimitIsValid) {
  Params p;
  p.stiffness = 0.5;
  p.interval = 1.0;  // α = 0.5 exactly: allowed
  EXPECT_EQ(validate(p), "");
  p.stiffness = 0.5000001;
  EXPECT_NE(validate(p).find("k*dt^2 must be at most 0.5"), std::string::npos);
}

TEST(Params, CohesionNamesReadBackAndTheDefaultIsWithinD2) {
  EXPECT_EQ(Params{}.cohesion, Cohesion::SecondActionDistance);
  for (Cohesion c : {Cohesion::SecondActionDistance, Cohesion::Unbounded}) {
    EXPECT_EQ(parseCohesion(cohesionName(c)), c);
    Params p;
    p.cohesion = c;
    EXPECT_EQ(validate(p), "");
  }
  EXPECT_STREQ(cohesionName(Cohesion::SecondActionDistance), "second_action_distance");
  EXPECT_STREQ(cohesionName(Cohesion::Unbounded), "unbounded");
  EXPECT_EQ(parseCohesion("within"), std::nullopt);
  EXPECT_EQ(parseCohesion(""), std::nullopt);
}

TEST(Params, CohesionActsWithinD2OrAtAnyDistance) {
  Params p;
  EXPECT_TRUE(cohesionActs(p, 5.999));
  EXPECT_FALSE(cohesionActs(p, 6.0));
  EXPECT_FALSE(cohesionActs(p, 1e6));
  p.cohesion = Cohesion::Unbounded;
  EXPECT_TRUE(cohesionActs(p, 6.0));
  EXPECT_TRUE(cohesionActs(p, 1e6));
}

}  // namespace
}  // namespace wp
