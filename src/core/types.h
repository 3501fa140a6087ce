// Fixed-size linear-algebra aliases used everywhere in Brisa (SI units).
#pragma once

#include <Eigen/Dense>

namespace brisa {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

}  // namespace brisa
