// Hull hydrodynamics and rigid-body Coriolis terms of paper Eq. 1.
#pragma once

#include "core/types.h"
#include "sim/model/boat_model.h"

namespace brisa {

/// -D(nu_r) nu_r with D = diag(d_lin + d_quad |nu_r|) (VRX / Yara hull
/// model, spec §2.2), surge term scaled by the astern factor when u_r < 0.
Vec6 hull_damping(const BoatModel& m, const Vec6& nu_r);

/// C_RB(nu) nu about a body origin offset from the CG, linear-velocity-
/// independent form (Fossen 2021, Ch. 3):
/// [m w x v + m w x (w x r_g);  m r_g x (w x v) + w x (I_o w)].
Vec6 rigid_body_coriolis(const BoatModel& m, const Vec6& nu);

/// C_A(nu_r) nu_r for a symmetric added-mass matrix (Fossen 2021, Ch. 6):
/// with [a; b] = M_A nu_r:  [w_r x a;  v_r x a + w_r x b].
Vec6 added_mass_coriolis(const BoatModel& m, const Vec6& nu_r);

}  // namespace brisa
