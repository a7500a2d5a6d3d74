// The deprecated spellings are deprecated: a use warns with a message that names the replacement,
// so a -Werror build stops at it (here angle::normalized(), whose replacement is wrapped()).
// covers: REQ-API-22
// expect: deprecated.*use wrapped\(\)
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;
#ifdef ROTKIT_TWIN
constexpr auto a = (370_deg).wrapped();
#else
constexpr auto a = (370_deg).normalized();
#endif
int main() { return a.value() > 0 ? 0 : 1; }
