#include "analysis/stiffness_reader.h"

#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::analysis {

StiffnessSummary read_stiffness_summary(const std::string& path) {
  const h5::File f(path, h5::File::Mode::kRead);
  return read_stiffness_summary(f);
}

StiffnessSummary read_stiffness_summary(const h5::File& f) {
  const std::string& path = f.path();
  if (!f.exists("stiffness")) throw InputError(path, "/stiffness", "not a stiffness.h5 (no /stiffness group)");
  StiffnessSummary s;
  s.rho_bulk = f.get_attr_double("stiffness", "rho_bulk");
  s.volume = f.get_attr_double("stiffness", "volume");
  for (const char* name : {"affine", "affine_normal", "affine_tangential", "relaxed"}) {
    const std::string key = std::string("stiffness/") + name + "/C_voigt";
    if (!f.exists(key)) continue;
    std::vector<std::size_t> dims;
    const std::vector<double> v = f.read_double(key, &dims);
    if (dims != std::vector<std::size_t>{6, 6}) throw InputError(path, key, "expected a 6 x 6 matrix");
    s.voigt[name] = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(v.data());
  }
  if (s.voigt.count("affine") == 0) throw InputError(path, "/stiffness/affine/C_voigt", "missing dataset");
  if (f.exists("christoffel/scene_direction")) {
    const std::vector<double> d = f.read_double("christoffel/scene_direction");
    if (d.size() == 3) s.scene_direction = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  for (const char* name : {"affine", "relaxed"}) {
    const std::string g = std::string("christoffel/scene_") + name;
    if (!f.exists(g + "/speed")) continue;
    const std::vector<double> v = f.read_double(g + "/speed"), p = f.read_double(g + "/polarization");
    if (v.size() != 3 || p.size() != 9) throw InputError(path, g, "expected 1 x 3 speeds and 1 x 3 x 3 polarizations");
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
