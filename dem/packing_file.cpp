#include "dem/packing_file.h"

#include <cstdio>
#include <unistd.h>
#include <vector>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"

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
  if (!origin.inputs.empty()) f.set_attr("packing", "preparation_inputs", origin.inputs);
  if (!origin.summary.empty()) f.set_attr("packing", "preparation_summary", origin.summary);
}

/// A file without the packing datasets is an InputError.
void require_packing(const h5::File& f, const std::string& scene_file, const std::string& key) {
  if (!f.exists("packing/position") || !f.exists("packing/radius"))
    throw InputError(scene_file, key, f.path() + " is not a grainwave packing (no /packing/position, /packing/radius)");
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

}  // namespace gw::dem
