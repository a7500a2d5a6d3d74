// rotkit/rotkit.hpp — the whole core (never Boost: see rotkit/boost_units.hpp for that bridge).
#ifndef ROTKIT_ROTKIT_HPP
#define ROTKIT_ROTKIT_HPP

#include "config.hpp"

#include "angle.hpp"
#include "axis.hpp"
#include "axis_angle.hpp"
#include "axis_rotation.hpp"
#include "board_orientation.hpp"
#include "checks.hpp"
#include "clarke_park.hpp"
#include "euler.hpp"
#include "fixed.hpp"
#include "frames.hpp"
#include "lut.hpp"
#include "mat.hpp"
#include "math/atan.hpp"
#include "math/sincos.hpp"
#include "math/sqrt.hpp"
#include "nearest_rotation.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rotation2.hpp"
#include "rotation3.hpp"
#include "rotation_between.hpp"
#include "rotation_cast.hpp"
#include "rotation_vector.hpp"
#include "signed_permutation.hpp"
#include "trig.hpp"
#include "vec.hpp"
#include "version.hpp"

#endif  // ROTKIT_ROTKIT_HPP
