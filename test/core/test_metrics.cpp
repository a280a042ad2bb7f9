// Tracking metrics (Remarks 5, 6) on hand-made sequences with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "pioneer_tracking/sim/metrics.hpp"

using namespace pioneer_tracking;

TEST(TrackingMetrics, ReachMaxRmsIntegralAfterReaching) {
  TrackingMetrics m(MetricsParams{0.05, 1e-4});
  // Errors at t = 0..5 (robot on the x axis): below the threshold from k = 2, still decreasing
  // at k = 3, stopped decreasing after k = 3: reached at t = 3.
  const double err[] = {0.3, 0.1, 0.04, 0.02, 0.03, 0.01};
  for (int k = 0; k < 6; ++k) m.add(k, Vec2(k, err[k]), Vec2(k, 0.0));
  const TrackingSummary s = m.summary();
  EXPECT_TRUE(s.reached);
  EXPECT_DOUBLE_EQ(s.reach_time, 3.0);
  EXPECT_EQ(s.samples, 6u);
  EXPECT_EQ(s.counted, 3u);
  EXPECT_DOUBLE_EQ(s.max_error, 0.03);
  EXPECT_DOUBLE_EQ(s.max_error_time, 4.0);
  EXPECT_NEAR(s.rms_error, std::sqrt((0.02 * 0.02 + 0.03 * 0.03 + 0.01 * 0.01) / 3.0), 1e-15);
  EXPECT_NEAR(s.integral_error, 0.02 + 0.03 + 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(s.final_error, 0.01);
  EXPECT_DOUBLE_EQ(s.path_length, 5.0);
  EXPECT_DOUBLE_EQ(s.duration, 5.0);
}

// A monotone approach does not pin the maximum at the threshold (the reason for the settle rule),
// while an overshoot after reaching is counted.
TEST(TrackingMetrics, ApproachExcludedOvershootCounted) {
  TrackingMetrics approach;
  for (int k = 0; k < 100; ++k) {
    const double e = 0.011 + 0.5 * std::pow(0.8, k);  // decays to 11 mm
    approach.add(0.1 * k, Vec2(0.0, e), Vec2(0.0, 0.0));
  }
  EXPECT_TRUE(approach.summary().reached);
  EXPECT_LT(approach.summary().max_error, 0.0115);

  // Reached (held below the threshold for 1 s), then an overshoot to 0.2 m: counted.
  TrackingMetrics overshoot;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    const double e = t < 1.0 ? 0.3 - 0.25 * t : (t < 2.5 ? 0.01 : (t < 3.0 ? 0.2 : 0.01));
    overshoot.add(t, Vec2(0.0, e), Vec2(0.0, 0.0));
  }
  EXPECT_TRUE(overshoot.summary().reached);
  EXPECT_NEAR(overshoot.summary().reach_time, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(overshoot.summary().max_error, 0.2);
}

// Sweeping through the reference (below the threshold for less than reach_hold) is not reaching
// it: the reach instant comes when the robot really settles.
TEST(TrackingMetrics, SweepThroughIsNotReaching) {
  MetricsParams p;
  p.reach_hold = 1.0;
  TrackingMetrics m(p);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    double e;
    if (t < 2.0) {
      e = 0.3 - 0.14 * t;  // approaching: 0.3 -> 0.02
    } else if (t < 2.5) {
      e = 0.02;  // 0.5 s under the threshold ...
    } else if (t < 4.0) {
      e = 0.07;  // ... then out again (0.07 m)
    } else {
      e = 0.012;  // settled
    }
    m.add(t, Vec2(0.0, e), Vec2(0.0, 0.0));
  }
  const TrackingSummary s = m.summary();
  ASSERT_TRUE(s.reached);
  EXPECT_NEAR(s.reach_time, 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.max_error, 0.012);
  // Never held long enough: never reached.
  TrackingMetrics brief(p);
  for (int k = 0; k < 8; ++k) brief.add(0.1 * k, Vec2(0.0, 0.01), Vec2(0.0, 0.0));
  EXPECT_FALSE(brief.summary().reached);
}

TEST(TrackingMetrics, NeverReached) {
  TrackingMetrics m;
  for (int k = 0; k < 10; ++k) m.add(0.1 * k, Vec2(1.0, 0.0), Vec2(0.0, 0.0));
  const TrackingSummary s = m.summary();
  EXPECT_FALSE(s.reached);
  EXPECT_EQ(s.counted, 0u);
  EXPECT_EQ(s.max_error, 0.0);
  EXPECT_DOUBLE_EQ(s.final_error, 1.0);
}

TEST(TrackingMetrics, ExcludedIntervalsAreLeftOut) {
  TrackingMetrics m(MetricsParams{0.05, 1e-4});
  // reached at t=0; a large error while the force field acts (t = 2..4) is not counted.
  for (int k = 0; k <= 8; ++k) {
    const bool excl = (k >= 2 && k <= 4) || k == 7;
    const double e = excl ? 0.5 : 0.01 * (k + 1);
    m.add(k, Vec2(0.0, e), Vec2(0.0, 0.0), excl);
  }
  const TrackingSummary s = m.summary();
  ASSERT_EQ(s.excluded.size(), 2u);
  EXPECT_DOUBLE_EQ(s.excluded[0].begin, 2.0);
  EXPECT_DOUBLE_EQ(s.excluded[0].end, 4.0);
  EXPECT_DOUBLE_EQ(s.excluded[1].begin, 7.0);
  EXPECT_DOUBLE_EQ(s.excluded[1].end, 7.0);
  EXPECT_DOUBLE_EQ(s.excluded_time, 4.0);  // dt of samples 2, 3, 4, 7
  EXPECT_EQ(s.counted, 5u);
  EXPECT_DOUBLE_EQ(s.max_error, 0.09);  // k = 8
}

TEST(TrackingMetrics, RejectsNonFiniteAndBackwardTime) {
  TrackingMetrics m;
  m.add(0.0, Vec2(0, 0), Vec2(0, 0));
  m.add(1.0, Vec2(0, 0), Vec2(0, 0));
  m.add(2.0, Vec2(NAN, 0), Vec2(0, 0));
  m.add(0.5, Vec2(0, 0), Vec2(0, 0));  // time went backwards
  m.add(NAN, Vec2(0, 0), Vec2(0, 0));
  m.add(3.0, Vec2(0, 0), Vec2(INFINITY, 0));
  EXPECT_EQ(m.rejected(), 4u);
  EXPECT_EQ(m.summary().samples, 2u);
  EXPECT_THROW(TrackingMetrics(MetricsParams{0.0, 1e-4}), InvalidParameter);
  EXPECT_THROW(TrackingMetrics(MetricsParams{0.05, -1.0}), InvalidParameter);
  EXPECT_THROW(TrackingMetrics(MetricsParams{0.05, 1e-4, -1.0}), InvalidParameter);
}
