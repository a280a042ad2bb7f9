#include "pioneer_tracking/sim/scenario.hpp"

namespace pioneer_tracking {

void Scenario::resolvePlant() {
  if (plant_theta_explicit) return;
  plant_theta = Theta::named(plant_name == "auto" ? profile.default_plant : plant_name);
}

ClosedLoopConfig Scenario::closedLoopConfig() const {
  ClosedLoopConfig c;
  c.plant.theta = plant_theta;
  c.plant.a = controller.model.a;  // one geometry: the controlled point is the same point
  c.robot = sim;
  c.robot.substeps = substeps;
  c.geometry = geometry;
  c.world = world;
  c.laser = laser_enabled;
  c.laser_params = laser;
  c.avoidance = avoidance;
  c.initial = initial;
  c.duration = duration;
  c.metrics = metrics;
  c.profile = profile;
  c.seed = seed;
  c.load_change_time = load_change_time;
  c.load_change_theta = load_change_theta;
  return c;
}

}  // namespace pioneer_tracking
