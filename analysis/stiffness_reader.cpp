#include "analysis/stiffness_reader.h"

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/stiffness_schema.h"

namespace gw::analysis {

StiffnessSummary read_stiffness_summary(const std::string& path) {
  const h5::File f(path, h5::File::Mode::kRead);
  return read_stiffness_summary(f);
}

StiffnessSummary read_stiffness_summary(const h5::File& f) {
  namespace sh = gw::stiffness_h5;
  StiffnessSummary s;
  s.rho_bulk = sh::read_rho_bulk(f);  // checks that /stiffness exists
  s.volume = sh::read_volume(f);
  for (const char* name : sh::kTensors) {
    const std::string key = sh::voigt_name(name);
    if (!f.exists(key)) continue;
    const std::array<double, 36> v = sh::read_voigt(f, key);
    s.voigt[name] = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(v.data());
  }
  if (s.voigt.count("affine") == 0) throw InputError(f.path(), sh::voigt_name("affine"), "dataset missing");
  if (const auto s0 = sh::read_initial_stress(f)) {
    s.prestress = true;
    s.initial_stress = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s0->data());
  }
  const std::array<double, 3> d = sh::read_scene_direction(f);
  s.scene_direction = Eigen::Vector3d(d[0], d[1], d[2]);
  for (const char* name : sh::kSpeedTensors) {
    const std::string g = sh::speeds_group(name, true);
    if (!f.exists(g + "/" + sh::kSpeed)) continue;
    const std::vector<double> v = sh::read_finite(f, g + "/" + sh::kSpeed, {1, 3});
    const std::vector<double> p = sh::read_finite(f, g + "/" + sh::kPolarization, {1, 3, 3});
    DirectionSpeeds ds;
    for (int w = 0; w < 3; ++w) {
      ds.speed[static_cast<std::size_t>(w)] = v[static_cast<std::size_t>(w)];
      ds.polarization[static_cast<std::size_t>(w)] = Eigen::Vector3d(p[3 * w], p[3 * w + 1], p[3 * w + 2]);
    }
    s.scene_speeds[name] = ds;
  }
  return s;
}

}  // namespace gw::analysis
