// From a laser scan to obstacles (Section 4.3 of the paper, "obstacle detection"): the returns of
// one scan, validated by checkScan (validators.hpp, REP 117) and put into the odom frame with the
// robot's pose at the scan's stamp, are cut into clusters where consecutive returns jump apart,
// and every cluster is fitted with straight segments (iterative end-point fit, "split"), so that a
// wall is recognised as a wall: a cluster with a segment at least `wall_length` long. Eigen + std
// only.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/parameters.hpp"

namespace pioneer_tracking {

struct ObstacleParams {
  double cluster_gap = 0.15;     ///< [m] consecutive returns further apart start a new cluster
  double gap_beams = 3.0;        ///< … or further than this many beam spacings at their range
  double split_distance = 0.04;  ///< [m] a return further than this from its segment splits it
  double wall_length = 0.8;      ///< [m] a cluster with a segment this long is a wall
  double max_range = 4.0;        ///< [m] returns further from the laser are ignored (the field
                                 ///< acts within D ≈ 0.7 m; this only bounds the work)
  double memory_time = 3.0;      ///< [s] returns that left the field of view are kept this long
                                 ///< (0: forget at once) …
  double memory_range = 1.5;     ///< [m] … while within this distance of the laser

  static const ParamTable<ObstacleParams>& params();
  ParamErrors validate() const;
};

/// A straight piece of a cluster: returns [first, last] (indices into ObstacleSet::points).
struct ObstacleSegment {
  std::size_t first = 0, last = 0;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();  ///< end points [m], odom frame
  double length() const { return (b - a).norm(); }
};

/// One cluster: returns [begin, end) and segments [seg_begin, seg_end).
struct ObstacleCluster {
  std::size_t begin = 0, end = 0;
  std::size_t seg_begin = 0, seg_end = 0;
  Vec2 centre = Vec2::Zero();  ///< mean of the returns [m]
  double radius = 0.0;         ///< largest distance of a return from the centre [m]
  bool wall = false;           ///< has a segment at least ObstacleParams::wall_length long
  std::size_t size() const { return end - begin; }
  int track = -1;                ///< its track (obstacle_tracking.hpp), −1: not tracked
  Vec2 velocity = Vec2::Zero();  ///< the track's velocity [m/s] (zero unless moving)
  bool moving = false;           ///< a confirmed moving obstacle
  bool truncated = false;        ///< touches the edge of the field of view: only partly seen
};

/// The obstacles of one scan, in the odom frame.
/// The force field (force_field.hpp) works on these points: the nearest return of any cluster is
/// the paper's obstacle position (xb, yb) and its distance the paper's dist_k; the segments tell
/// the principal obstacle from "another obstacle in the normal direction" (distn_k, the V-shape
/// escape).
struct ObstacleSet {
  double stamp = 0.0;                ///< [s] the scan's stamp
  Pose2 laser_pose;                  ///< the laser in odom at the stamp
  std::vector<Vec2> points;          ///< every return used, in beam order [m]
  std::vector<std::size_t> segment;  ///< per return: the index of its segment
  std::vector<std::size_t> cluster;  ///< per return: the index of its cluster
  std::vector<double> seen;          ///< per return: the stamp of the scan that measured it
  std::vector<ObstacleSegment> segments;
  std::vector<ObstacleCluster> clusters;

  void clear();
  bool empty() const { return points.empty(); }
  /// Appends one return (its cluster and segment indices as given).
  void push(const Vec2& p, std::size_t seg, std::size_t clu, double when);
};

/// Work buffers of extractObstacles and rememberObstacles, for a caller that runs them on every
/// scan (ScanObstacles): kept from call to call, nothing is allocated per scan. Optional: the
/// results never depend on it.
struct ObstacleWork {
  std::vector<double> radius2;  ///< rememberObstacles: the remembered clusters' squared radii
  std::vector<std::size_t> source;
  std::vector<std::pair<std::size_t, std::size_t>> todo, done;
  std::vector<std::size_t> seg_map, clu_map, sizes, candidates;
  std::vector<Vec2> sums;
};

/// Clusters and segments the returns `points_laser` (laser frame, beam order, as checkScan gives
/// them; `angle_increment` the scan's) with the laser at `laser_in_odom`. Never throws.
/// `fov_min`, `fov_max`: the scan's field of view in the laser frame; a cluster within two beams
/// of its edge is `truncated` (only partly seen). Unknown (the defaults): none is.
void extractObstacles(const std::vector<Vec2>& points_laser, double angle_increment,
                      const Pose2& laser_in_odom, const ObstacleParams& params, ObstacleSet& out,
                      double fov_min = -kInf, double fov_max = kInf, ObstacleWork* work = nullptr);

/// Short-term memory for a laser that sees only forward (the LMS200's 180°): appends to `now` (the
/// obstacles of the scan at now.stamp, field of view [fov_min, fov_max] in the laser frame) the
/// returns of `before` that are now outside that field of view, at most memory_time old and
/// within memory_range of the laser — an obstacle the robot turns away from is not forgotten
/// while it is still beside it. Each remembered cluster keeps its segments. Static obstacles only:
/// returns of clusters tracked as moving are not remembered (a mover not yet confirmed can leave
/// a trace for at most memory_time).
void rememberObstacles(const ObstacleSet& before, double fov_min, double fov_max,
                       const ObstacleParams& params, ObstacleSet& now,
                       ObstacleWork* work = nullptr);

/// A short history of the robot's pose (base_link in odom) by stamp, to put a scan where the robot
/// was when it was taken (the LMS200 stamps a scan half a scan before its receipt, odometry arrives
/// at receipt): linear interpolation between the two poses around the stamp (the yaw along the
/// shorter arc), extrapolation with the last twist for at most `max_extrapolation` seconds.
class PoseHistory {
 public:
  explicit PoseHistory(double span = 2.0, double max_extrapolation = 0.15)
      : span_(span), max_extrapolation_(max_extrapolation) {}
  /// Adds a pose with its velocities (u [m/s], ω [rad/s]); stamps must increase (others ignored).
  void add(double stamp, const Pose2& pose, double u, double omega);
  /// The pose at `stamp`; false when the stamp lies outside the history (older than its first
  /// pose, or newer than the last by more than max_extrapolation).
  bool at(double stamp, Pose2& pose) const;
  void clear() { entries_.clear(); }
  bool empty() const { return entries_.empty(); }
  double newest() const { return entries_.empty() ? 0.0 : entries_.back().stamp; }

 private:
  struct Entry {
    double stamp;
    Pose2 pose;
    double u, omega;
  };
  double span_, max_extrapolation_;
  std::vector<Entry> entries_;
};

}  // namespace pioneer_tracking
