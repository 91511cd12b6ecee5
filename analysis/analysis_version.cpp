// Anchors the gw_analysis library (its modules are added file by file); reports the FFTW version in use.
#include <fftw3.h>

namespace gw::analysis {
/// The FFTW version string the analysis library was linked with.
const char* fftw_version_string() { return fftw_version; }
}  // namespace gw::analysis
