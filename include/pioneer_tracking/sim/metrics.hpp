// Tracking metrics as the paper defines them (Remarks 5 and 6): the error between x_ref(t) and
// the robot's controlled point at the same t, counted once the path is reached and while the
// force field is not acting. Declares MetricsParams, TrackingSummary and TrackingMetrics.
#pragma once

#include <cstddef>
#include <vector>

#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// "Reached" is the project's reading of Remark 5, which the paper does not define. The path is
/// reached at the first sample k such that
///   (a) the approach is over: the error has stopped decreasing at k (e(k+1) > e(k) − settle_step),
///   (b) it is on the path: the error stays below `reach_threshold` from k for `reach_hold` s.
/// Why not simply "first below the threshold": a robot converging from afar crosses the threshold
/// while still approaching, so the maximum after that instant is the threshold itself (≈ 47 mm on
/// the paper's circle with 50 mm) and says nothing about tracking; and a robot sweeping through
/// the reference at its turn-rate limit (the loaded plant on the circle: 19 mm, then 70 mm)
/// has not reached it. A robot that did reach the path (held it for reach_hold) and leaves it
/// again is counted: its later error is part of the maximum.
struct MetricsParams {
  double reach_threshold = 0.05;  ///< [m] the error must be below this to count as reached
  double settle_step = 1e-4;      ///< [m] approach over when the error drops less than this
                                  ///< from one sample to the next
  double reach_hold = 1.0;        ///< [s] the error must stay below reach_threshold this long

  static const ParamTable<MetricsParams>& params();
  ParamErrors validate() const;
};

/// A closed time interval [begin, end] [s].
struct Interval {
  double begin = 0.0;
  double end = 0.0;
};

struct TrackingSummary {
  std::size_t samples = 0;         ///< samples added
  std::size_t counted = 0;         ///< samples in max/RMS/integral (after reach, not excluded)
  bool reached = false;            ///< the robot reached the path (see the file comment)
  double reach_time = 0.0;         ///< [s] when it did (meaningful when reached)
  double max_error = 0.0;          ///< [m] after reaching, outside excluded samples
  double max_error_time = 0.0;     ///< [s] when max_error occurred
  double rms_error = 0.0;          ///< [m] root mean square over the counted samples
  double integral_error = 0.0;     ///< [m·s] Σ e_k·(t_k − t_{k−1}) over the counted samples
  double final_error = 0.0;        ///< [m] error of the last sample
  double excluded_time = 0.0;      ///< [s] time spent in excluded samples (Σ dt)
  std::vector<Interval> excluded;  ///< excluded intervals, from first to last flagged sample
  double path_length = 0.0;        ///< [m] length travelled by the controlled point
  double duration = 0.0;           ///< [s] time of the last sample minus the first
};

/// Accumulates the metrics sample by sample (O(1) per sample except the interval list and the
/// bounded reach candidate).
///
/// The error at time t is the distance between the reference point x_ref(t) and the robot's
/// controlled point at the same t. It counts only once the robot "has reached the geometric
/// pre-defined path" (Remark 5), and only while the force field is not acting (Remark 6): samples
/// flagged `excluded` are left out, and the excluded intervals are recorded.
///
/// Online with bounded memory: only the samples of the current reach candidate (at most
/// reach_hold / period of them) are buffered until the hold is confirmed or broken.
class TrackingMetrics {
 public:
  /// Throws InvalidParameter when `params` does not validate.
  explicit TrackingMetrics(const MetricsParams& params = {});

  /// Adds one sample at time t [s] (non-decreasing). `excluded` marks samples during which the
  /// force field acts. Non-finite samples are ignored and counted in rejected().
  void add(double t, const Vec2& reference, const Vec2& actual, bool excluded = false);

  TrackingSummary summary() const;
  std::size_t rejected() const { return rejected_; }

 private:
  MetricsParams params_;
  TrackingSummary s_;
  double sum_sq_ = 0.0;
  void count(double t, double e, double dt);

  struct Pending {
    double t, e, dt;
  };
  std::vector<Pending> candidate_;  ///< samples since the reach candidate (empty: none)

  bool have_prev_ = false;
  double prev_t_ = 0.0;
  double prev_e_ = 0.0;
  double prev_dt_ = 0.0;
  bool prev_excluded_ = true;
  double first_t_ = 0.0;
  Vec2 prev_actual_ = Vec2::Zero();
  bool in_excluded_ = false;
  std::size_t rejected_ = 0;
};

}  // namespace pioneer_tracking
