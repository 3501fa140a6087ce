#include "sim/physics/hull.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

Vec6 random_nu(Rng& r) {
  Vec6 nu;
  for (int i = 0; i < 6; ++i) nu[i] = r.uniform(-2.0, 2.0);
  return nu;
}

TEST(Hull, CoriolisTermsDoNoWork) {
  // C(nu) is skew-symmetric (Fossen 2021, Ch. 3): nu' C(nu) nu = 0
  Rng r(3);
  for (int i = 0; i < 100; ++i) {
    const Vec6 nu = random_nu(r);
    EXPECT_NEAR(nu.dot(rigid_body_coriolis(eboat(), nu)), 0.0, 1e-9);
    EXPECT_NEAR(nu.dot(added_mass_coriolis(eboat(), nu)), 0.0, 1e-9);
  }
}

TEST(Hull, DampingDissipates) {
  Rng r(4);
  for (int i = 0; i < 100; ++i) {
    const Vec6 nu = random_nu(r);
    EXPECT_LT(nu.dot(hull_damping(eboat(), nu)), 0.0);
  }
}

TEST(Hull, SurgeDampingMatchesSpecAndAsternFactor) {
  Vec6 nu = Vec6::Zero();
  nu[0] = 2.0;
  EXPECT_NEAR(hull_damping(eboat(), nu)[0], -(5.13 + 7.24 * 2.0) * 2.0, 1e-12);  // spec §2.2
  nu[0] = -2.0;
  EXPECT_NEAR(hull_damping(eboat(), nu)[0], 1.3 * (5.13 + 7.24 * 2.0) * 2.0, 1e-12);
}

TEST(Hull, RigidBodyCoriolisMatchesNewtonEulerAboutTheOrigin) {
  // m (w x v + w x (w x r_g)) and I_o-based moment, evaluated by hand
  const BoatModel& m = eboat();
  Vec6 nu;
  nu << 1.0, 0.2, 0.0, 0.1, 0.0, 0.3;
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const Vec6 c = rigid_body_coriolis(m, nu);
  const Vec3 f = m.mass_kg * (w.cross(v) + w.cross(w.cross(m.r_g)));
  const Vec3 t = w.cross(m.inertia_o * w) + m.mass_kg * m.r_g.cross(w.cross(v));
  EXPECT_TRUE(c.head<3>().isApprox(f, 1e-12));
  EXPECT_TRUE(c.tail<3>().isApprox(t, 1e-12));
}

TEST(Hull, MunkMomentOfSwayAddedMass) {
  // diagonal M_A with Y_vdot > X_udot: C_A nu gives N = (Y_vdot - X_udot) u v
  Vec6 nu = Vec6::Zero();
  nu[0] = 2.0;
  nu[1] = 0.5;
  EXPECT_NEAR(added_mass_coriolis(eboat(), nu)[5], (124.0 - 0.0) * 2.0 * 0.5, 1e-12);
}

TEST(Hull, AddedMassCoriolisIsTheDenseFormulaOfTheDiagonalMatrix) {
  // added_mass_coriolis takes M_A as its diagonal: M_A must be diagonal and
  // the term equal to [w x a; v x a + w x b] with [a; b] = M_A nu (dense)
  const BoatModel& m = eboat();
  EXPECT_EQ(m.m_a, Mat6(m.m_a.diagonal().asDiagonal()));
  Rng r(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec6 nu = random_nu(r);
    const Vec6 ab = m.m_a * nu;
    const Vec3 a = ab.head<3>(), b = ab.tail<3>(), v = nu.head<3>(), w = nu.tail<3>();
    Vec6 dense;
    dense.head<3>() = w.cross(a);
    dense.tail<3>() = v.cross(a) + w.cross(b);
    EXPECT_TRUE(added_mass_coriolis(m, nu).isApprox(dense, 1e-14)) << trial;
  }
}

}  // namespace
}  // namespace brisa
