// The tracker's RViz markers: the namespaces, ids and actions in their order, for a step while
// tracking free and one while avoiding (what a viewer's display relies on).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/ros/visualization.hpp"

using namespace pioneer_tracking;

namespace {

std::string describe(const visualization_msgs::MarkerArray& arr) {
  std::string out;
  for (const auto& m : arr.markers) {
    out += m.ns + "/" + std::to_string(m.id) +
           (m.action == visualization_msgs::Marker::DELETE ? " delete" : "") + "; ";
  }
  return out;
}

TrackerStep trackingStep(double stamp, const Vec2& point) {
  TrackerStep s;
  s.publish = true;
  s.mode = TrackerMode::kTracking;
  s.stamp = stamp;
  s.point = point;
  s.has_point = true;
  s.reference = point + Vec2(0.01, 0.0);
  return s;
}

}  // namespace

TEST(TrackerMarkers, FreeTrackingDrawsThePathsAndTheZones) {
  TrackerCore core(ControllerParams::defaults(), TrackerParams{}, makeCircle(CircleSpec{}));
  TrackerMarkers markers("odom");
  const TrackerStep s = trackingStep(1.0, Vec2(0.6, 0.0));
  markers.add(s);
  const auto arr = markers.build(core, s);
  EXPECT_EQ(describe(arr),
            "desired_path/0; real_path/0; reference/0; controlled_point/0; zone_d/0; zone_D/0; "
            "obstacles/0 delete; obstacles/1 delete; segments/0 delete; modified_path/0 delete; "
            "alpha/0 delete; nearest/0 delete; ");
  EXPECT_EQ(arr.markers[1].points.size(), 2u);   // one point drawn as a segment of length 0
  EXPECT_EQ(arr.markers[4].points.size(), 49u);  // the circle of radius d
  EXPECT_GT(arr.markers[0].points.size(), 100u);
  for (const auto& m : arr.markers) {
    EXPECT_EQ(m.header.frame_id, "odom");
    EXPECT_DOUBLE_EQ(m.header.stamp.toSec(), 1.0);
  }
}

TEST(TrackerMarkers, AvoidingDrawsTheModifiedPathTheArrowAndTheNearestReturn) {
  TrackerCore core(ControllerParams::defaults(), TrackerParams{}, makeCircle(CircleSpec{}));
  TrackerMarkers markers("map");
  TrackerStep s = trackingStep(2.0, Vec2(0.0, 0.6));
  s.avoidance.mode = AvoidanceMode::kAvoiding;
  s.avoidance.reference.now = Vec2(0.1, 0.7);
  s.avoidance.reference.next = Vec2(0.1, 0.8);
  s.avoidance.have_obstacle = true;
  s.avoidance.obstacle = Vec2(0.3, 0.6);
  markers.add(s);
  const auto arr = markers.build(core, s);
  EXPECT_EQ(describe(arr),
            "desired_path/0; real_path/0; reference/0; controlled_point/0; zone_d/0; zone_D/0; "
            "obstacles/0 delete; obstacles/1 delete; segments/0 delete; modified_path/0; "
            "alpha/0; nearest/0; ");
  const auto& arrow = arr.markers[10];
  ASSERT_EQ(arrow.points.size(), 2u);
  EXPECT_NEAR(arrow.points[1].y - arrow.points[0].y, 0.5, 1e-12);  // along the reference's step
  EXPECT_DOUBLE_EQ(arr.markers[11].pose.position.x, 0.3);
}

TEST(TrackerMarkers, NoTravelledPathBeforeAMeasuredStep) {
  TrackerCore core(ControllerParams::defaults(), TrackerParams{}, makeCircle(CircleSpec{}));
  TrackerMarkers markers("odom");
  TrackerStep s = trackingStep(0.5, Vec2(0.6, 0.0));
  s.has_point = false;  // a watchdog step
  markers.add(s);
  EXPECT_EQ(markers.travelledPoints(), 0u);
  const auto arr = markers.build(core, s);
  EXPECT_EQ(arr.markers[1].ns, "reference");  // no real_path marker at all
}
