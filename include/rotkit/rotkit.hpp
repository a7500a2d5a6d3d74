// rotkit/rotkit.hpp — the whole core (never Boost: see rotkit/boost_units.hpp for that bridge).
#ifndef ROTKIT_ROTKIT_HPP
#define ROTKIT_ROTKIT_HPP

#include "config.hpp"
#include "angle.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"
#include "math/atan.hpp"
#include "trig.hpp"
#include "vec.hpp"
#include "mat.hpp"
#include "axis.hpp"
#include "checks.hpp"
#include "rotation2.hpp"
#include "rotation3.hpp"
#include "axis_rotation.hpp"
#include "frames.hpp"
#include "quaternion.hpp"
#include "axis_angle.hpp"
#include "euler.hpp"
#include "rotation_cast.hpp"
#include "nearest_rotation.hpp"
#include "fixed.hpp"
#include "clarke_park.hpp"
#include "lut.hpp"

#endif  // ROTKIT_ROTKIT_HPP
