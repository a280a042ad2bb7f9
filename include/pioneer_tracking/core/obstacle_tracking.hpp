// Moving obstacles (Section 4.3, eq. 20): the compact clusters of consecutive scans are associated
// into tracks, and each track's velocity is estimated in the odom frame, where the robot's own
// motion cancels. Declares TrackingParams, ObstacleTrack and ObstacleTracker. Eigen + std only.
#pragma once

#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/parameters.hpp"

namespace pioneer_tracking {

struct TrackingParams {
  double gate = 0.3;            ///< [m] association gate (plus max_speed × the time unseen)
  double max_speed = 1.2;       ///< [m/s] fastest obstacle expected (A3: 0.8 u_max; margin)
  double window = 0.6;          ///< [s] velocity = least-squares slope over this window
  int confirm = 4;              ///< scans before a track's velocity is trusted
  double moving_speed = 0.15;   ///< [m/s] moving above this; static again below half of it
  double lost_time = 0.5;       ///< [s] a track not seen this long is dropped
  double compact_radius = 0.5;  ///< [m] larger clusters (and walls) are static, not tracked
  double size_jump = 0.1;       ///< [m] a cluster radius jumping more restarts the track
  double static_match = 0.03;   ///< [m] a cluster whose returns lie this close to its returns
                                ///< of a window ago has not moved, whatever its centre did
  double range = 2.5;           ///< [m] only clusters this close to the laser are tracked (far
                                ///< walls seen at grazing incidence break into sliding pieces).
                                ///< 4 m knows a person walking at the robot early enough for a
                                ///< lane change, but makes a Pioneer driving a parallel circle
                                ///< 2.4 m away a threat to give way to (docs/algorithm.md, 22)

  static const ParamTable<TrackingParams>& params();
  ParamErrors validate() const;
};

struct ObstacleTrack {
  int id = 0;
  Vec2 position = Vec2::Zero();  ///< latest centre [m], odom frame
  Vec2 velocity = Vec2::Zero();  ///< eq. (20), smoothed [m/s]
  bool moving = false;
  int hits = 0;            ///< scans associated (since its size last jumped)
  double radius = 0.0;     ///< its cluster's radius at the last scan [m]
  double last_seen = 0.0;  ///< [s]
  /// (stamp, centre) over the window, oldest first (a few entries: a vector, erased at the front)
  std::vector<std::pair<double, Vec2>> history;
  std::vector<std::pair<double, std::vector<Vec2>>> shapes;  ///< (stamp, returns) over the window
  double displaced = 0.0;  ///< how far its surface moved over the window [m] (see .cpp)
  double speed() const { return velocity.norm(); }
  double heading() const;  ///< atan2 of the velocity, eq. (20) [rad]
};

/// Eq. (20) is a backward difference of two positions; on a laser cluster's centre
/// (σ ≈ 2 mm per scan here) a one-sample difference is ±3 cm/s of noise per 0.1 s, so the velocity
/// is the least-squares slope of the centre over a short window (`window`, 0.6 s) — eq. (20)
/// averaged, the same estimator for a constant velocity. The heading is atan2 of it.
///
/// Only compact clusters are tracked (radius ≤ compact_radius, not a wall, not cut by the edge of
/// the field of view): the nearest return of a wall slides along it as the robot drives, and so
/// does the visible piece of anything the field of view cuts, which a tracker would read as motion;
/// walls, large and truncated clusters stay static. A track is "moving" once confirmed (`confirm`
/// scans) and faster than moving_speed, and static again below half of it (hysteresis), so laser
/// noise does not make a box move. The centre of a static box still moves as the robot drives round
/// it (its faces come into view one after the other), so a track is moving only if its *surface*
/// moved too: the quarter of its returns nearest to its returns of a window ago are further than
/// static_match from them (a static box's old face still matches; a mover's whole surface has
/// shifted). A track whose cluster changes size (a piece of a wall sliding into view, a box turning
/// another face to the laser) restarts its estimate. Association: nearest neighbour within a gate
/// that grows with the time since the track was seen; a track unseen for lost_time dies; an
/// unassociated cluster starts a track.
class ObstacleTracker {
 public:
  explicit ObstacleTracker(const TrackingParams& params = {});
  void setParams(const TrackingParams& p) { params_ = p; }
  /// Associates the scan's fresh compact clusters (those measured at set.stamp) with the tracks,
  /// updates them, and writes each cluster's track, velocity and moving flag into `set`.
  void update(ObstacleSet& set);
  const std::vector<ObstacleTrack>& tracks() const { return tracks_; }
  void reset();

 private:
  // The phases of update().
  /// The fresh compact clusters worth tracking, into cand_.
  void selectCandidates(const ObstacleSet& set);
  /// Greedy nearest-neighbour association of cand_ to the tracks within the gates, into
  /// track_of_; an unmatched candidate starts a new track.
  void associate(const ObstacleSet& set);
  /// Cluster `c` of `set` seen again by track `tr`: history, velocity (eq. 20 smoothed), the
  /// surface test and the moving flag.
  void updateTrack(ObstacleTrack& tr, const ObstacleSet& set, std::size_t c);
  /// The surface test: tr.displaced from the returns of the oldest shape in the window.
  void updateDisplacement(ObstacleTrack& tr, const ObstacleSet& set, std::size_t c);
  /// A new track as default-constructed, with the buffers of a dropped one when there is one.
  ObstacleTrack newTrack();

  TrackingParams params_;
  std::vector<ObstacleTrack> tracks_;
  int next_id_ = 1;
  // Work buffers of update(), kept between scans (no allocation per scan).
  std::vector<std::size_t> cand_;
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs_;
  std::vector<int> track_of_;
  std::vector<bool> track_used_;
  std::vector<double> near_;
  std::vector<std::vector<Vec2>> spare_shapes_;  ///< buffers of shapes that left a window, reused
  std::vector<ObstacleTrack> spare_tracks_;      ///< dropped tracks, their buffers reused
};

}  // namespace pioneer_tracking
