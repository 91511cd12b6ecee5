#include "dem/packing_file.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <vector>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "dem/engine.h"
#include "dem/particle_order.h"

namespace gw::dem {

namespace {

void write_contents(h5::File& f, const System& s, const PackingStats& st, const std::string& scene_file,
                    const std::string& scene_text, const PackingOrigin& origin) {
  write_provenance(f, "dem_run (packing)", scene_file, scene_text, "");
  const std::size_t n = s.particles.size();
  std::vector<double> x;
  x.reserve(3 * n);
  for (const Vec3& p : s.particles.position) x.insert(x.end(), {p.x, p.y, p.z});
  f.write("packing/position", x, {n, 3}, "m");
  f.write("packing/radius", s.particles.radius, {n}, "m");
  const std::vector<bool> r = find_rattlers(s, st.min_contacts);
  f.write("packing/rattler", std::vector<std::uint8_t>(r.begin(), r.end()), {n});
  f.set_attr("packing", "box_lo", std::vector<double>{s.box.lo.x, s.box.lo.y, s.box.lo.z});
  f.set_attr("packing", "box_hi", std::vector<double>{s.box.hi.x, s.box.hi.y, s.box.hi.z});
  f.set_attr("packing", "periodic", std::vector<double>{double(s.box.periodic[0]), double(s.box.periodic[1]),
                                                         double(s.box.periodic[2])});
  std::vector<double> wall_z;
  std::string names;
  for (const Wall& w : s.walls) {
    wall_z.push_back(w.position);
    names += (names.empty() ? "" : ",") + w.name;
  }
  f.write("packing/walls/position", wall_z, {wall_z.size()}, "m");
  f.set_attr("packing/walls/position", "names", names);
  const std::string g = "packing/stats";
  f.write(g + "/stress", std::vector<double>(st.stress.begin(), st.stress.end()), {6}, "Pa");
  f.write(g + "/fabric", std::vector<double>(st.fabric.begin(), st.fabric.end()), {6}, "1");
  f.set_attr(g, "volume_fraction", st.volume_fraction);
  f.set_attr(g, "coordination", st.coordination);
  f.set_attr(g, "coordination_no_rattlers", st.coordination_no_rattlers);
  f.set_attr(g, "n_rattlers", double(st.n_rattlers));
  f.set_attr(g, "rattler_min_contacts", double(st.min_contacts));
  f.set_attr(g, "pressure", st.pressure);
  f.set_attr(g, "stress_anisotropy", st.stress_anisotropy);
  f.set_attr(g, "fabric_anisotropy", st.fabric_anisotropy);
  f.set_attr(g, "mean_normal_force", st.mean_normal_force);
  // The tangential springs of a frictional preparation (one per pair of the list, and per particle and
  // wall), so that a run that reads the packing starts from the state a run that prepared it starts from.
  if (s.has_list_springs()) {
    std::vector<std::int64_t> pairs;
    std::vector<double> xi;
    for (std::size_t e = 0; e < s.list.n_pairs(); ++e) {
      pairs.insert(pairs.end(), {std::int64_t{s.list.first()[e]}, std::int64_t{s.list.partner()[e]}});
      const Vec3& v = s.pair_spring.list()[e];
      xi.insert(xi.end(), {v.x, v.y, v.z});
    }
    f.write("packing/springs/pairs", pairs, {s.list.n_pairs(), 2});
    f.write("packing/springs/xi", xi, {s.list.n_pairs(), 3}, "m");
    if (!s.walls.empty() && s.wall_spring.size() == s.walls.size() && s.wall_spring[0].size() == n) {
      std::vector<double> w;
      for (const auto& ws : s.wall_spring)
        for (const Vec3& v : ws) w.insert(w.end(), {v.x, v.y, v.z});
      f.write("packing/springs/walls", w, {s.walls.size(), n, 3}, "m");
    }
  }
  if (!origin.inputs.empty()) f.set_attr("packing", "preparation_inputs", origin.inputs);
  if (!origin.summary.empty()) f.set_attr("packing", "preparation_summary", origin.summary);
}

/// A file without the packing datasets is an InputError.
void require_packing(const h5::File& f, const std::string& scene_file, const std::string& key) {
  if (!f.exists("packing/position") || !f.exists("packing/radius"))
    throw InputError(scene_file, key, f.path() + " is not a grainwave packing (no /packing/position, /packing/radius)");
}

/// The walls of /packing/walls (positions and names).
void read_walls(const h5::File& f, System& s) {
  if (!f.exists("packing/walls/position")) return;
  const std::vector<double> wz = f.read_double("packing/walls/position");
  const std::string names = f.get_attr_string("packing/walls/position", "names");
  for (std::size_t k = 0, start = 0; k < wz.size(); ++k) {
    const std::size_t end = std::min(names.find(',', start), names.size());
    Wall w;
    w.name = names.substr(start, end - start);
    w.axis = 2;
    w.side = w.name == "bottom" ? -1 : 1;
    w.position = w.position0 = wz[k];
    w.area = s.box.length(0) * s.box.length(1);
    s.walls.push_back(w);
    start = end + 1;
  }
}

/// The springs of /packing/springs onto the list of the packing as read (built here; the run's Engine
/// keeps springs that match its list, dem/engine.h), matched by their particles (assign_springs_by_pair).
void read_springs(const h5::File& f, System& s, const std::string& path, const std::string& scene_file, const std::string& key) {
  if (!f.exists("packing/springs/xi")) return;
  std::vector<std::size_t> dp, dx;
  const std::vector<std::int64_t> pairs = f.read_int("packing/springs/pairs", &dp);
  const std::vector<double> xi = f.read_double("packing/springs/xi", &dx);
  const std::size_t n = s.particles.size();
  if (dp.size() != 2 || dp[1] != 2 || dx.size() != 2 || dx[1] != 3 || dx[0] != dp[0])
    throw InputError(scene_file, key, path + ": /packing/springs/pairs must be M x 2 and /packing/springs/xi M x 3");
  std::vector<PairSpring> springs;
  springs.reserve(dp[0]);
  for (std::size_t e = 0; e < dp[0]; ++e) {
    const std::int64_t i = pairs[2 * e], j = pairs[2 * e + 1];
    if (i < 0 || j < 0 || i >= static_cast<std::int64_t>(n) || j >= static_cast<std::int64_t>(n) || i == j)
      throw InputError(scene_file, key, path + ": /packing/springs/pairs row " + std::to_string(e) +
                                            " is not a pair of distinct particles in 0.." + std::to_string(n - 1));
    const Vec3 v{xi[3 * e], xi[3 * e + 1], xi[3 * e + 2]};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw InputError(scene_file, key, path + ": /packing/springs/xi row " + std::to_string(e) + " is not finite");
    const auto a = static_cast<std::uint32_t>(i), b = static_cast<std::uint32_t>(j);
    springs.push_back(a < b ? PairSpring{a, b, v} : PairSpring{b, a, -v});
  }
  rebuild_lists(s);
  assign_springs_by_pair(s, std::move(springs));
  if (f.exists("packing/springs/walls")) {
    std::vector<std::size_t> dw;
    const std::vector<double> w = f.read_double("packing/springs/walls", &dw);
    if (dw.size() != 3 || dw[0] != s.walls.size() || dw[1] != n || dw[2] != 3)
      throw InputError(scene_file, key, path + ": /packing/springs/walls must be n_walls x N x 3");
    s.wall_spring.assign(s.walls.size(), std::vector<Vec3>(n));
    for (std::size_t k = 0; k < s.walls.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) s.wall_spring[k][i] = {w[3 * (k * n + i)], w[3 * (k * n + i) + 1], w[3 * (k * n + i) + 2]};
  }
}

}  // namespace

void write_packing_file(const std::string& path, const System& s, const PackingStats& st,
                        const std::string& scene_file, const std::string& scene_text, const PackingOrigin& origin) {
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  try {
    {
      h5::File f(tmp, h5::File::Mode::kCreate);
      write_contents(f, s, st, scene_file, scene_text, origin);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw IoError("cannot rename " + tmp + " to " + path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

PackingOrigin read_packing_origin(const std::string& path, const std::string& scene_file, const std::string& key) {
  const h5::File f(path, h5::File::Mode::kRead);
  require_packing(f, scene_file, key);
  return {f.get_attr_string_or("packing", "preparation_inputs", ""),
          f.get_attr_string_or("packing", "preparation_summary", "")};
}

void read_packing_file(const std::string& path, double density, System& s, const std::string& scene_file,
                       const std::string& key) {
  const h5::File f(path, h5::File::Mode::kRead);
  require_packing(f, scene_file, key);
  std::vector<std::size_t> dims;
  const std::vector<double> x = f.read_double("packing/position", &dims);
  const std::vector<double> a = f.read_double("packing/radius");
  if (dims.size() != 2 || dims[1] != 3 || dims[0] != a.size() || a.empty())
    throw InputError(scene_file, key, path + ": /packing/position must be N x 3 with N = size of /packing/radius > 0");
  const std::vector<double> lo = f.get_attr_doubles("packing", "box_lo"), hi = f.get_attr_doubles("packing", "box_hi");
  const std::vector<double> per = f.get_attr_doubles("packing", "periodic");
  if (lo.size() != 3 || hi.size() != 3 || per.size() != 3)
    throw InputError(scene_file, key, path + ": /packing needs attributes box_lo, box_hi, periodic (3 values each)");
  s.particles = Particles{};
  s.list = NeighbourList(s.list.skin());
  s.pair_spring.edit().clear();
  s.wall_spring.clear();
  s.wall_candidates.clear();
  for (std::size_t i = 0; i < a.size(); ++i) s.particles.add({x[3 * i], x[3 * i + 1], x[3 * i + 2]}, a[i], density);
  s.box.lo = {lo[0], lo[1], lo[2]};
  s.box.hi = {hi[0], hi[1], hi[2]};
  for (int d = 0; d < 3; ++d) s.box.periodic[d] = per[d] != 0.0;
  s.walls.clear();
  read_walls(f, s);
  read_springs(f, s, path, scene_file, key);
}

}  // namespace gw::dem
