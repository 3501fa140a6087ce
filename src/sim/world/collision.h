// Collision check: the hull footprint at the boat's pose against every
// obstacle of an ObstacleSet at time t (broad phase: the grid and the
// moving list; narrow phase: contact.h). No allocation, const, thread-safe.
//
// Tunnelling (docs/world.md): two outlines can pass through each other
// between two checks only if, between them, some hull point moves farther
// than the hull's smallest width (0.96 m, the beam) plus the obstacle's
// width. check_motion() sub-divides a move (a big dt, fast bodies) so that no
// check is more than half the smallest width apart; a corner that only
// grazes the hull between two checks (shallower than about half the travel
// between them) can still be missed.
#pragma once

#include "sim/world/contact.h"
#include "sim/world/footprint.h"
#include "sim/world/geometry.h"
#include "sim/world/obstacle_set.h"

namespace brisa {

struct CollisionResult {
  bool collided = false;
  bool invalid_input = false;  ///< non-finite pose or time: nothing was checked, collided = false
  int obstacle = -1;           ///< the lowest index among the obstacles touched
  int count = 0;               ///< how many obstacles the hull touches
  Contact contact;             ///< with `obstacle`, in the NED plane (normal: obstacle -> hull)
  double t_s = 0.0;            ///< time of the check that found it
};

class CollisionChecker {
 public:
  explicit CollisionChecker(const HullFootprint& hull = HullFootprint::eboat()) : hull_(hull) {}

  const HullFootprint& hull() const { return hull_; }

  /// The footprint at `boat` against every obstacle at time t_s [s].
  CollisionResult check(const ObstacleSet& set, const Pose2& boat, double t_s) const;

  /// Checks along a straight move from `from` (t0) to `to` (t1), heading by
  /// the shorter turn, at sub-steps small enough that nothing tunnels
  /// (max_check_spacing_m()); `from` itself is not checked (the previous
  /// step did). Returns the first sub-step that collides.
  CollisionResult check_motion(const ObstacleSet& set, const Pose2& from, const Pose2& to,
                               double t0_s, double t1_s) const;

  /// Largest hull-point travel between two checks that cannot tunnel [m].
  double max_check_spacing_m() const { return 0.5 * hull_.min_width_m(); }

 private:
  HullFootprint hull_;
};

}  // namespace brisa
