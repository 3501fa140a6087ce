// Collisions of the hull footprint (docs/world.md, "Collisions"): detected
// in the right step at 4 m/s (a kinematic pose integrated here, dt 0.01 s),
// no false contact 0.5 m clear, concave islands, moving obstacles, bad input,
// and the grid broad phase agrees with checking every obstacle.
#include "sim/world/collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/units.h"

namespace brisa {
namespace {

constexpr double kDt = 0.01, kSpeed = 4.0;
constexpr double kHalfBeam = 0.9584 / 2.0, kBow = 1.2447;

Obstacle buoy(double n, double e, double r = 0.5) { return {Circle{r}, {n, e, 0.0}, Fixed{}, ""}; }

// Straight run at kSpeed along heading psi from `start`; the first step k
// (pose after k steps, time k dt) that collides, or -1 within max_steps.
int first_colliding_step(const ObstacleSet& set, Pose2 start, int max_steps, CollisionResult* hit = nullptr) {
  const CollisionChecker checker;
  for (int k = 0; k <= max_steps; ++k) {
    const double s = kSpeed * kDt * k;
    const Pose2 p{start.north_m + s * std::cos(start.heading_rad), start.east_m + s * std::sin(start.heading_rad),
                  start.heading_rad};
    const CollisionResult r = checker.check(set, p, k * kDt);
    if (r.collided) {
      if (hit) *hit = r;
      return k;
    }
  }
  return -1;
}

TEST(Collision, HeadOnIntoABuoyAtFourMetresPerSecondInTheRightStep) {
  // buoy r = 0.5 at 20 m ahead: the bow (x = 1.2447) reaches 19.5 m when
  // 0.04 k >= 18.2553, k >= 456.38: step 457 (456 leaves 15 mm of water)
  for (const double psi : {0.0, 1.0, -2.5}) {
    const ObstacleSet set({buoy(20.0 * std::cos(psi), 20.0 * std::sin(psi))});
    CollisionResult hit;
    EXPECT_EQ(first_colliding_step(set, {0, 0, psi}, 1000, &hit), 457) << "heading " << psi;
    EXPECT_EQ(hit.obstacle, 0);
    EXPECT_NEAR(hit.contact.depth_m, kBow + 0.04 * 457 - 19.5, 1e-9);
    // normal from the buoy toward the boat: straight back along the course
    EXPECT_NEAR(hit.contact.normal.x(), -std::cos(psi), 1e-9);
    EXPECT_NEAR(hit.contact.normal.y(), -std::sin(psi), 1e-9);
  }
}

TEST(Collision, GrazingAWallInTheRightStep) {
  // a quay: box 200 x 1 m, its west face at east = 9.5; the boat heads 0.1
  // rad east of north, so it closes at 4 sin(0.1) m/s. The hull point
  // farthest east is the vertex maximising sin(psi) x + cos(psi) y: (0.20,
  // 0.4792): 0.2 sin 0.1 + 0.4792 cos 0.1 = 0.49678 m.
  const double psi = 0.1;
  const ObstacleSet set({{Box{100.0, 0.5}, {100.0, 10.0, 0.0}, Fixed{}, "quay"}});
  const double reach = 0.2 * std::sin(psi) + kHalfBeam * std::cos(psi);
  const int expected = static_cast<int>(std::ceil((9.5 - reach) / (kSpeed * std::sin(psi) * kDt)));
  CollisionResult hit;
  EXPECT_EQ(first_colliding_step(set, {0, 0, psi}, 5000, &hit), expected);
  EXPECT_NEAR(hit.contact.normal.x(), 0.0, 1e-9);  // pushed back west
  EXPECT_NEAR(hit.contact.normal.y(), -1.0, 1e-9);
}

TEST(Collision, GrazingABuoyMatchesADenselySampledOutline) {
  // buoy 1 cm inside the beam line: first touched by the forward shoulder.
  // Reference: distance from the buoy to 20 000 points along the outline.
  const double r = 0.5, e = kHalfBeam + r - 0.01;
  const ObstacleSet set({buoy(30.0, e, r)});
  const HullFootprint hull = HullFootprint::eboat();
  int expected = -1;
  for (int k = 0; k <= 2000 && expected < 0; ++k) {
    const Vec2 c(30.0 - kSpeed * kDt * k, e);  // buoy in the body frame (heading north)
    for (int i = 0; i < hull.size() && expected < 0; ++i) {
      const Vec2 a = hull.vertex(i), b = hull.vertex((i + 1) % hull.size());
      for (int s = 0; s <= 2000; ++s)
        if ((a + (b - a) * (s / 2000.0) - c).norm() <= r) {
          expected = k;
          break;
        }
    }
  }
  ASSERT_GT(expected, 0);
  EXPECT_EQ(first_colliding_step(set, {0, 0, 0}, 2000), expected);
}

TEST(Collision, NoFalseContactPassingHalfAMetreClear) {
  // buoy (r 0.5) and a quay face 0.5 m off the beam, passed along their whole length
  const double clear = 0.5;
  const ObstacleSet set({buoy(30.0, kHalfBeam + clear + 0.5, 0.5), buoy(30.0, -kHalfBeam - clear - 1.5, 1.5),
                         {Box{50.0, 1.0}, {50.0, kHalfBeam + clear + 4.0 + 1.0, 0.0}, Fixed{}, ""}});
  EXPECT_EQ(first_colliding_step(set, {-10, 0, 0}, 2000), -1);
  EXPECT_EQ(first_colliding_step(set, {-10, 4.0, 0}, 2000), -1);
}

TEST(Collision, ConcaveIslandNotchIsWaterNotLand) {
  // U open to the north: arms east 0..7 and 13..20, floor at north 5
  const ObstacleSet set({{Polygon{{{0, 0}, {0, 20}, {20, 20}, {20, 13}, {5, 13}, {5, 7}, {20, 7}, {20, 0}}},
                          {}, Fixed{}, "u"}});
  const CollisionChecker c;
  EXPECT_FALSE(c.check(set, {12, 10, 0}, 0).collided);           // in the notch, 2.5 m from each wall
  EXPECT_FALSE(c.check(set, {10, 10, kPi / 2}, 0).collided);     // across the notch (2.5 m long in 6 m)
  EXPECT_FALSE(c.check(set, {5.0 + kHalfBeam + 0.01, 10, kPi / 2}, 0).collided);  // 1 cm off the floor
  const CollisionResult wall = c.check(set, {12, 12.6, 0}, 0);    // beam reaches east 13.079
  ASSERT_TRUE(wall.collided);
  EXPECT_NEAR(wall.contact.normal.y(), -1.0, 1e-9);               // the east wall pushes west
  EXPECT_TRUE(c.check(set, {10, 3.5, 0}, 0).collided);            // aground: wholly on the west arm
  EXPECT_TRUE(c.check(set, {4.5, 10, 0}, 0).collided);            // bow into the notch floor
}

TEST(Collision, TinyRockInsideTheFootprintCollides) {
  const ObstacleSet set({{Polygon{{{0, 0}, {0.1, 0}, {0, 0.1}}}, {}, Fixed{}, ""}});
  EXPECT_TRUE(CollisionChecker().check(set, {0, 0, 0}, 0).collided);
}

TEST(Collision, MovingVesselRunsIntoAStoppedBoat) {
  // a 4 x 2 m vessel heading west at 2 m/s from 30 m east: its bow reaches
  // the boat's side (east 0.4792) when 28 - 2 t <= 0.4792, t >= 13.7604 s
  Obstacle v{Box{2.0, 1.0}, {0, 30, -kPi / 2}, ConstantVelocity{{0.0, -2.0}}, "ferry"};
  const ObstacleSet set({v});
  const CollisionChecker c;
  int first = -1;
  for (int k = 0; k < 2000 && first < 0; ++k)
    if (c.check(set, {0, 0, 0}, k * kDt).collided) first = k;
  EXPECT_EQ(first, 1377);
}

TEST(Collision, CheckMotionSubdividesALongMove) {
  // a 0.2 m wide post jumped over by one 3 m move: check() at the end misses it, check_motion does not
  const ObstacleSet set({buoy(3.0, 0.0, 0.1)});
  const CollisionChecker c;
  const Pose2 from{0.0, 0, 0}, to{6.0, 0, 0};
  EXPECT_FALSE(c.check(set, to, 1.0).collided);
  const CollisionResult r = c.check_motion(set, from, to, 0.0, 1.0);
  EXPECT_TRUE(r.collided);
  EXPECT_GT(r.t_s, 0.0);
  EXPECT_LT(r.t_s, 1.0);
  // the step of the issue never needs sub-steps: 0.04 m << half the beam
  EXPECT_GT(c.max_check_spacing_m(), 10.0 * kSpeed * kDt);
}

TEST(Collision, NonFinitePoseIsFlaggedNotCollided) {
  const ObstacleSet set({buoy(0, 0)});
  const CollisionChecker c;
  for (const Pose2 p : {Pose2{NAN, 0, 0}, Pose2{0, INFINITY, 0}, Pose2{0, 0, NAN}}) {
    const CollisionResult r = c.check(set, p, 0.0);
    EXPECT_TRUE(r.invalid_input);
    EXPECT_FALSE(r.collided);
  }
  EXPECT_TRUE(c.check(set, {0, 0, 0}, NAN).invalid_input);
  EXPECT_TRUE(c.check_motion(set, {0, 0, 0}, {NAN, 0, 0}, 0, 1).invalid_input);
  EXPECT_FALSE(c.check(ObstacleSet(), {0, 0, 0}, 0.0).collided);  // no obstacles
}

TEST(Collision, GridAgreesWithCheckingEveryObstacle) {
  // 500 buoys and a few boxes in 200 x 200 m; 3000 random poses: the grid
  // (and the lowest-index rule) must give what a one-obstacle set gives
  Rng rng(7);
  std::vector<Obstacle> obs;
  for (int i = 0; i < 500; ++i) obs.push_back(buoy(rng.uniform(0, 200), rng.uniform(0, 200), rng.uniform(0.2, 2.0)));
  for (int i = 0; i < 20; ++i)
    obs.push_back({Box{rng.uniform(0.5, 6), rng.uniform(0.5, 3)},
                   {rng.uniform(0, 200), rng.uniform(0, 200), rng.uniform(-kPi, kPi)}, Fixed{}, ""});
  const ObstacleSet set(obs);
  std::vector<ObstacleSet> singles;
  for (const Obstacle& o : obs) singles.emplace_back(std::vector<Obstacle>{o});
  const CollisionChecker c;
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose2 p{rng.uniform(-5, 205), rng.uniform(-5, 205), rng.uniform(-kPi, kPi)};
    const CollisionResult r = c.check(set, p, 0.0);
    int lowest = -1, count = 0;
    for (int i = 0; i < static_cast<int>(obs.size()); ++i)
      if (c.check(singles[i], p, 0.0).collided) {
        if (lowest < 0) lowest = i;
        ++count;
      }
    ASSERT_EQ(r.obstacle, lowest) << "pose " << k;
    ASSERT_EQ(r.count, count);
    hits += r.collided;
  }
  EXPECT_GT(hits, 50);  // the test exercised contacts
}

}  // namespace
}  // namespace brisa
