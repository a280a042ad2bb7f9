#include "pioneer_tracking/sim/metrics.hpp"

#include <cmath>

namespace pioneer_tracking {

const ParamTable<MetricsParams>& MetricsParams::params() {
  static const ParamTable<MetricsParams> table = {
      makeParam("reach_threshold", &MetricsParams::reach_threshold, Range::openClosed(0.0, 10.0),
                "m", "error below which the robot can count as having reached the path (Remark 5)"),
      makeParam("settle_step", &MetricsParams::settle_step, Range::closed(0.0, 1.0), "m",
                "the approach is over when the error drops by less than this per sample"),
      makeParam("reach_hold", &MetricsParams::reach_hold, Range::closed(0.0, 60.0), "s",
                "the error must stay below reach_threshold this long to count as reached"),
  };
  return table;
}

ParamErrors MetricsParams::validate() const { return validateTable(*this, params()); }

TrackingMetrics::TrackingMetrics(const MetricsParams& params) : params_(params) {
  throwIfInvalid(params_.validate());
}

void TrackingMetrics::add(double t, const Vec2& reference, const Vec2& actual, bool excluded) {
  if (!std::isfinite(t) || !reference.allFinite() || !actual.allFinite() ||
      (have_prev_ && t < prev_t_)) {
    ++rejected_;
    return;
  }
  const double e = (reference - actual).norm();
  const double dt = have_prev_ ? t - prev_t_ : 0.0;
  if (have_prev_) {
    s_.path_length += (actual - prev_actual_).norm();
  } else {
    first_t_ = t;
  }
  ++s_.samples;
  s_.final_error = e;
  s_.duration = t - first_t_;

  if (excluded) {
    candidate_.clear();  // the force field acts: no judgement of the tracking
    s_.excluded_time += dt;
    if (!in_excluded_) {
      s_.excluded.push_back({t, t});
      in_excluded_ = true;
    }
    s_.excluded.back().end = t;
  } else {
    in_excluded_ = false;
    if (s_.reached) {
      count(t, e, dt);
    } else if (e >= params_.reach_threshold) {
      candidate_.clear();  // left the threshold: the candidate did not hold
    } else {
      if (candidate_.empty() && have_prev_ && !prev_excluded_ &&
          prev_e_ < params_.reach_threshold && e >= prev_e_ - params_.settle_step) {
        // The previous sample was below the threshold and the error stopped decreasing there.
        candidate_.push_back({prev_t_, prev_e_, prev_dt_});
      }
      if (!candidate_.empty()) {
        candidate_.push_back({t, e, dt});
        if (t - candidate_.front().t >= params_.reach_hold - 1e-9) {
          s_.reached = true;
          s_.reach_time = candidate_.front().t;
          for (const Pending& p : candidate_) count(p.t, p.e, p.dt);
          candidate_.clear();
          candidate_.shrink_to_fit();
        }
      }
    }
  }
  prev_e_ = e;
  prev_dt_ = dt;
  prev_excluded_ = excluded;
  have_prev_ = true;
  prev_t_ = t;
  prev_actual_ = actual;
}

void TrackingMetrics::count(double t, double e, double dt) {
  ++s_.counted;
  sum_sq_ += e * e;
  s_.integral_error += e * dt;
  if (e > s_.max_error || s_.counted == 1) {
    s_.max_error = e;
    s_.max_error_time = t;
  }
  s_.rms_error = std::sqrt(sum_sq_ / static_cast<double>(s_.counted));
}

TrackingSummary TrackingMetrics::summary() const { return s_; }

}  // namespace pioneer_tracking
