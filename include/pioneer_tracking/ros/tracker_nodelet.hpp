// The tracker as a nodelet (pioneer_tracking/TrackerNodelet), so it can share a process with a
// driver: the same Tracker class as tracker_node.
#pragma once

#include <nodelet/nodelet.h>

#include <memory>

#include "pioneer_tracking/ros/tracker.hpp"

namespace pioneer_tracking {

class TrackerNodelet : public nodelet::Nodelet {
 public:
  /// Sends one zero command when the manager unloads it.
  ~TrackerNodelet() override;

 private:
  /// Builds the Tracker; with an invalid parameter it stays inert (the manager keeps running).
  void onInit() override;
  std::unique_ptr<Tracker> tracker_;
};

}  // namespace pioneer_tracking
