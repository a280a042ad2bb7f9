// Angle helpers.
#pragma once

namespace pioneer_tracking {

/// Wraps an angle to [-π, π). Finite input gives finite output; NaN stays NaN.
double wrapToPi(double angle);

}  // namespace pioneer_tracking
