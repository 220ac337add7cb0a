// The linear stage's step rule (host/calibrate/linear_step.hpp): proportional from one point; a
// secant from two, which lands on the target of an affine figure in one step; a stop where the
// two points say the figure does not follow the parameter (inside the seeds' spread, or against
// it) and at a bound.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host/calibrate/linear_step.hpp"

using namespace gbdvib;

TEST(LinearStep, OnePointScalesTheParameterByValueOverFigure) {
  const LinearStep s = linear_step({{2.0, 10.0, 0.0, 1}}, 15.0, 0.0, 10.0);
  ASSERT_TRUE(s.x);
  EXPECT_DOUBLE_EQ(*s.x, 3.0);
}

TEST(LinearStep, TheSecantOfAnAffineFigureLandsOnItsTarget) {
  // f = 5 + 2x (an offset that proportionality would overshoot): from x 1 and 3 to f 20 at x 7.5.
  auto f = [](double x) { return 5.0 + 2.0 * x; };
  const LinearStep s = linear_step({{1.0, f(1.0), 0.5, 3}, {3.0, f(3.0), 0.5, 3}}, 20.0, 0.0, 100.0);
  ASSERT_TRUE(s.x);
  EXPECT_NEAR(*s.x, 7.5, 1e-12);
  EXPECT_NEAR(f(*s.x), 20.0, 1e-12);
  // Proportionality from the last point alone would have given 3 · 20 / 11 = 5.45, f 15.9.
}

TEST(LinearStep, TheSecantTakesTheLatestPointAtAnotherValue) {
  // A repeated value (a stage resumed at its start) is not a secant of zero length.
  const LinearStep s = linear_step({{1.0, 7.0, 0.0, 1}, {3.0, 11.0, 0.0, 1}, {3.0, 11.0, 0.0, 1}}, 20.0, 0.0, 100.0);
  ASSERT_TRUE(s.x);
  EXPECT_NEAR(*s.x, 7.5, 1e-12);
}

TEST(LinearStep, AMoveInsideTheSeedsSpreadStops) {
  // The seventh calibration's eps_theta stage (bench/results/calibration_bounded/): x0.6 gave a UCS of
  // 198.97 +- 8.3 MPa, x0.557 203.53 +- 16 (3 seeds each); 2 se of the difference = 2 sqrt(8.3^2/3 +
  // 16^2/3) = 20.8 MPa > 4.56.
  const LinearStep s = linear_step({{0.6, 198.97, 8.3, 3}, {0.557, 203.53, 16.0, 3}}, 184.7, 0.2, 1.5);
  EXPECT_FALSE(s.x);
  EXPECT_NE(s.why.find("does not follow the parameter"), std::string::npos) << s.why;
  // The same two means with a tenth of the spread are a real, if reversed, response.
  const LinearStep t = linear_step({{0.6, 198.97, 0.83, 3}, {0.557, 203.53, 1.6, 3}}, 184.7, 0.2, 1.5);
  EXPECT_FALSE(t.x);
  EXPECT_NE(t.why.find("against the parameter"), std::string::npos) << t.why;
}

TEST(LinearStep, AFigureOfTheOtherSignStops) {
  const LinearStep s = linear_step({{1.0, -3.0, 0.0, 1}}, 5.0, 0.0, 10.0);
  EXPECT_FALSE(s.x);
  EXPECT_NE(s.why.find("another sign"), std::string::npos) << s.why;
}

TEST(LinearStep, AParameterAtZeroCannotBeScaled) {
  const LinearStep s = linear_step({{0.0, 3.0, 0.0, 1}}, 5.0, -1.0, 10.0);
  EXPECT_FALSE(s.x);
  EXPECT_NE(s.why.find("is 0"), std::string::npos) << s.why;
}

TEST(LinearStep, TheStepIsClampedAndStopsAtTheBound) {
  const LinearStep s = linear_step({{2.0, 10.0, 0.0, 1}}, 40.0, 0.0, 5.0);
  ASSERT_TRUE(s.x);
  EXPECT_DOUBLE_EQ(*s.x, 5.0);
  const LinearStep t = linear_step({{2.0, 10.0, 0.0, 1}, {5.0, 16.0, 0.0, 1}}, 40.0, 0.0, 5.0);
  EXPECT_FALSE(t.x);
  EXPECT_NE(t.why.find("bounds"), std::string::npos) << t.why;
}
