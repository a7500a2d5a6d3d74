// covers: REQ-API-15
// expect: rotkit: a Boost\.Units quantity of dimension other than plane angle cannot be used as an angle
//
// Adding a Boost.Units length to a rotkit angle does not compile, and the diagnostic says that
// the quantity is not a plane angle (rotkit/boost_units.hpp). The twin adds a Boost degree
// quantity the way that works: converted explicitly with rotkit::from_boost.
#include <rotkit/boost_units.hpp>

#include <boost/units/systems/si/length.hpp>

using namespace rotkit::literals;

#ifdef ROTKIT_TWIN
constexpr auto sum = 30_deg + rotkit::from_boost(60.0 * boost::units::degree::degrees);
static_assert(sum == 90_deg);
#else
const auto sum = 30_deg + 2.0 * boost::units::si::meters;
#endif

int main() { return 0; }
