#include "dem/snapshots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "common/errors.h"
#include "common/xml_text.h"

namespace gw::dem {
namespace {

constexpr const char* kGroup = "snapshots/";

/// The name of snapshot k's group under /snapshots.
std::string index_name(std::size_t k) {
  char name[24];
  std::snprintf(name, sizeof name, "%06zu", k);
  return name;
}

/// Whether `name` is "<stem>.xdmf" or "<stem>_sweep_<digits>.xdmf" (snapshot_xdmf_path()'s names).
bool is_xdmf_name_of(const std::string& name, const std::string& stem) {
  const std::string ext = ".xdmf", sweep = stem + "_sweep_";
  if (name == stem + ext) return true;
  if (name.size() <= sweep.size() + ext.size() || name.compare(0, sweep.size(), sweep) != 0 ||
      name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
    return false;
  const auto first = name.begin() + static_cast<std::ptrdiff_t>(sweep.size()), last = name.end() - 5;
  return std::all_of(first, last, [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

/// Whether the XDMF file at `path` refers to the HDF5 file `h5_name`: its first data item's text begins with
/// "<h5_name>:/" (snapshot_xdmf() writes one within its first kilobyte).
bool refers_to(const std::filesystem::path& path, const std::string& h5_name) {
  std::ifstream f(path, std::ios::binary);
  std::string head(4096, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  const std::size_t item = head.find("Format=\"HDF\">");
  return item != std::string::npos && head.compare(item + 13, h5_name.size() + 2, h5_name + ":/") == 0;
}

void append(std::vector<double>& out, const Vec3& x) { out.insert(out.end(), {x.x, x.y, x.z}); }

/// Rows [k n, (k + 1) n) of a series of `width` values per row.
std::vector<double> rows(const std::vector<double>& v, std::size_t k, std::size_t n, std::size_t width) {
  const auto first = v.begin() + static_cast<std::ptrdiff_t>(k * n * width);
  return std::vector<double>(first, first + static_cast<std::ptrdiff_t>(n * width));
}

/// One HDF5 dataset as an XDMF DataItem.
void data_item(std::ostream& o, const std::string& ref, std::size_t n, int width, const char* type, int precision) {
  o << "          <DataItem Dimensions=\"" << n;
  if (width > 1) o << ' ' << width;
  o << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << ref
    << "</DataItem>\n";
}

void attribute(std::ostream& o, const std::string& name, const char* kind, const std::string& ref, std::size_t n,
               int width, const char* type = "Float") {
  o << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">\n";
  data_item(o, ref, n, width, type, 8);
  o << "        </Attribute>\n";
}

}  // namespace

void record_snapshot(const System& s, const std::vector<Vec3>& position0, const ContactSample& sample,
                     SnapshotRecord& r) {
  const Particles& P = s.particles;
  const std::size_t n = P.size();
  const bool rot = P.has_rotation(), has_stress = sample.has_stress(n);
  r.time.push_back(s.time);
  for (std::size_t i = 0; i < n; ++i) {
    append(r.position, s.box.wrap(P.position[i]));
    append(r.velocity, P.velocity[i]);
    append(r.angular_velocity, rot ? P.omega[i] : Vec3{});
    append(r.displacement, s.box.minimum_image(P.position[i] - position0[i]));
    // σ_p = (1/V_p) Σ_c f^c ⊗ (x_p − x^c), V_p = 4/3 π a³ (Luding 2004, Eq. (8), restricted to one particle).
    const double a = P.radius[i], inv_v = 1.0 / (4.0 / 3.0 * M_PI * a * a * a);
    // Voigt xx, yy, zz, yz, xz, xy (contact_sample.h) to the row-major 3 × 3 tensor.
    constexpr int kVoigt[9] = {0, 5, 4, 5, 1, 3, 4, 3, 2};
    for (const int q : kVoigt) r.stress.push_back(has_stress ? inv_v * sample.stress[static_cast<std::size_t>(q)][i] : 0.0);
  }
}

std::size_t n_snapshots(std::int64_t steps, std::int64_t every) {
  return every > 0 ? static_cast<std::size_t>(steps / every + 1) : 0;
}

double snapshot_bytes(std::size_t n_particles, std::int64_t steps, std::int64_t every) {
  return double(n_snapshots(steps, every)) * double(n_particles) * kSnapshotBytesPerParticle;
}

void write_snapshots(h5::File& f, const System& s, const SnapshotRecord& r, const std::string& prefix) {
  const std::string g = prefix + kGroup;
  const std::size_t n = s.particles.size();
  f.write(g + "time", r.time, "s");
  f.write(g + "radius", s.particles.radius, {n}, "m");
  f.set_attr(prefix + "snapshots", "n_particles", double(n));
  f.set_attr(g + "time", "note", "one group per snapshot, named by its index (%06d): /snapshots/000000 is t = 0");
  std::vector<std::int64_t> vertex(n);
  std::iota(vertex.begin(), vertex.end(), 0);
  f.write(g + "vertex", vertex, {n});  // the Polyvertex connectivity: one vertex cell per particle
  const std::vector<std::int64_t> rank(n, 0);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const std::string p = g + index_name(k) + "/";
    f.write(p + "position", rows(r.position, k, n, 3), {n, 3}, "m");
    f.write(p + "velocity", rows(r.velocity, k, n, 3), {n, 3}, "m/s");
    f.write(p + "angular_velocity", rows(r.angular_velocity, k, n, 3), {n, 3}, "rad/s");
    f.write(p + "displacement", rows(r.displacement, k, n, 3), {n, 3}, "m");
    f.write(p + "stress", rows(r.stress, k, n, 9), {n, 9}, "Pa");
    f.set_attr(p + "stress", "note", "row-major 3 x 3: (1/V_p) sum_c f^c (x) (x_p - x^c), V_p = 4/3 pi a^3, "
                                     "compression positive");
    f.write(p + "rank", rank, {n});
    f.set_attr(p.substr(0, p.size() - 1), "time", r.time[k]);
  }
}

std::string snapshot_xdmf(const std::string& h5_name, const std::string& prefix, std::size_t n,
                          const std::vector<double>& time) {
  std::ostringstream o;
  o.precision(17);
  const std::string base = xml_escaped(h5_name) + ":/" + prefix + kGroup;
  o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < time.size(); ++k) {
    const std::string g = base + index_name(k) + "/";
    o << "      <Grid Name=\"snapshot_" << index_name(k) << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << time[k] << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n";
    data_item(o, base + "vertex", n, 1, "Int", 8);
    o << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
    data_item(o, g + "position", n, 3, "Float", 8);
    o << "        </Geometry>\n";
    attribute(o, "radius", "Scalar", base + "radius", n, 1);
    attribute(o, "velocity", "Vector", g + "velocity", n, 3);
    attribute(o, "angular_velocity", "Vector", g + "angular_velocity", n, 3);
    attribute(o, "displacement", "Vector", g + "displacement", n, 3);
    attribute(o, "stress", "Tensor", g + "stress", n, 9);
    attribute(o, "rank", "Scalar", g + "rank", n, 1, "Int");
    o << "      </Grid>\n";
  }
  o << "    </Grid>\n  </Domain>\n</Xdmf>";
  return o.str();
}

std::string snapshot_xdmf_path(const std::string& run_path, const std::string& tag) {
  const bool h5 = run_path.size() > 3 && run_path.compare(run_path.size() - 3, 3, ".h5") == 0;
  const std::string stem = h5 ? run_path.substr(0, run_path.size() - 3) : run_path;
  return stem + (tag.empty() ? "" : "_" + tag) + ".xdmf";
}

std::vector<std::string> remove_stale_snapshot_xdmf(const std::string& run_path, const std::vector<std::string>& written) {
  namespace fs = std::filesystem;
  const fs::path run(run_path), dir = run.has_parent_path() ? run.parent_path() : fs::path(".");
  const std::string h5_name = run.filename().string(), xdmf = fs::path(snapshot_xdmf_path(h5_name)).filename().string();
  const std::string stem = xdmf.substr(0, xdmf.size() - 5);
  std::vector<std::string> kept, removed;
  for (const std::string& w : written) kept.push_back(fs::path(w).filename().string());
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_xdmf_name_of(name, stem) || std::find(kept.begin(), kept.end(), name) != kept.end()) continue;
    if (!it->is_regular_file(ec) || !refers_to(it->path(), xml_escaped(h5_name))) continue;
    std::error_code rm;
    if (!fs::remove(it->path(), rm) && rm)
      throw IoError("cannot remove " + it->path().string() + ", the XDMF file of an earlier run onto " + run_path +
                    " (it names datasets the new run file does not have): " + rm.message());
    removed.push_back(it->path().string());
  }
  return removed;
}

}  // namespace gw::dem
