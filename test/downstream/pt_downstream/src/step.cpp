// Links the installed pioneer_tracking core and runs one controller step; exit 0 when the command
// is finite, valid and within the limits.
#include <pioneer_tracking/core/controller.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace pioneer_tracking;
  LinearAlgebraController ctrl(ControllerParams::paperPreset());
  const TrajectoryPtr circle = makeCircle(CircleSpec{});
  const ControllerOutput out = ctrl.step(State{}, *circle, 0.0);
  std::printf("uc = %.4f m/s, wc = %.4f rad/s\n", out.command.u, out.command.omega);
  const bool ok =
      out.valid && std::abs(out.command.u) <= 0.6 && std::abs(out.command.omega) <= 1.05;
  return ok ? 0 : 1;
}
