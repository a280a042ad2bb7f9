// Writing a run's results: the per-sample CSV log and the JSON summary. Text only, fixed
// formatting, so the same run gives byte-identical files.
#pragma once

#include <ostream>
#include <string>

#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/scenario.hpp"

namespace pioneer_tracking {

/// The CSV header (column names, SI units documented in the README).
std::string runCsvHeader();

/// One row per sample: time, true state, measured state, reference, desired point, computed and
/// applied commands, desired velocities, error, and the flags valid, saturated_u,
/// saturated_omega, counted (after reaching and outside excluded intervals), excluded; then the
/// nearest laser return, and the force field: avoidance (0 disabled, 1 free, 2 avoiding,
/// 3 returning), x_alpha/y_alpha (the point the controller tracks), force |F| and alpha [rad],
/// dist [m], escape (−1, 0, +1), obstacle_ahead (the stop zone capped u).
void writeRunCsv(std::ostream& os, const ClosedLoopResult& result);

/// The summary as JSON: the scenario's identity and settings, and the metrics of Remarks 5/6.
void writeRunSummaryJson(std::ostream& os, const Scenario& scenario,
                         const ClosedLoopResult& result);

/// A one-line human summary for the terminal.
/// DIR/timing.json: the wall-clock time per decision (ClosedLoopResult::cycle_wall_time): mean,
/// median, p95, max [s] and the count. Not deterministic, unlike log.csv and summary.json.
void writeRunTimingJson(std::ostream& os, const Scenario& scenario, const ClosedLoopResult& result);

std::string runSummaryLine(const Scenario& scenario, const ClosedLoopResult& result);

}  // namespace pioneer_tracking
