// Generic lift/drag of a foil (paper Eqs. 4-5), shared by sail, rudder, keel.
#pragma once

#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/step_data.h"

namespace brisa {

/// Lift and drag of `foil` in the apparent flow `flow` (fluid velocity
/// relative to the foil, where the fluid goes) at its centre of pressure.
/// chord: unit vector leading -> trailing edge; span: unit vector along the
/// span. Only the flow in the section plane (perpendicular to the span)
/// acts. alpha = angle(flow, chord) in 0..pi; drag along the flow; lift
/// perpendicular to it, rotated from the flow toward the side the flow
/// pushes the foil to, so C_L(alpha) > 0 pushes that way for alpha < 90 deg.
/// Writes flow, speed, alpha, C_L, C_D and force into out (point untouched).
void foil_force(const Foil& foil, const Vec3& chord, const Vec3& span, const Vec3& flow,
                FoilData& out);

}  // namespace brisa
