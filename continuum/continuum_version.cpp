// Anchors the gw_continuum library and checks, at build time, that deal.II's headers are usable.
#include <deal.II/base/revision.h>
#include <deal.II/base/config.h>

namespace gw::continuum {
/// The deal.II version the continuum solver was built against.
const char* deal_ii_version_string() { return DEAL_II_PACKAGE_VERSION; }
}  // namespace gw::continuum
