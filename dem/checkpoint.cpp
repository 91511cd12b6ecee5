#include "dem/checkpoint.h"

#include <cmath>
#include <cstdint>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "common/temp_output.h"

namespace gw::dem {
namespace {

constexpr const char* kFormat = "grainwave dem_run checkpoint";
const std::string kState = "state/", kRecord = "record/", kRun = "run", kStability = "run/stability";

/// The motion state of a wall, one dataset each under state/walls/.
struct WallField {
  const char* name;
  double Wall::*member;
  const char* units;
};
constexpr WallField kWallFields[] = {
    {"position", &Wall::position, "m"},           {"velocity", &Wall::velocity, "m/s"},
    {"velocity_pred", &Wall::velocity_pred, "m/s"}, {"force", &Wall::force, "N"},
    {"travel_since_build", &Wall::travel_since_build, "m"}, {"position_before", &Wall::position_before, "m"}};

/// The recorded series, one dataset each under record/; `per_sample` values per sample, of the energy
/// cadence or the probe cadence.
enum class Cadence { kEnergy, kProbe };
enum class Width { kOne, kWalls, kSlabs6, kSlabs3 };
struct SeriesField {
  const char* name;
  std::vector<double> RunRecord::*member;
  const char* units;
  Cadence cadence;
  Width width;
};
constexpr SeriesField kSeries[] = {
    {"energy/time", &RunRecord::energy_time, "s", Cadence::kEnergy, Width::kOne},
    {"energy/kinetic", &RunRecord::kinetic, "J", Cadence::kEnergy, Width::kOne},
    {"energy/rotational", &RunRecord::rotational, "J", Cadence::kEnergy, Width::kOne},
    {"energy/elastic_normal", &RunRecord::elastic_normal, "J", Cadence::kEnergy, Width::kOne},
    {"energy/elastic_tangential", &RunRecord::elastic_tangential, "J", Cadence::kEnergy, Width::kOne},
    {"energy/wall_work", &RunRecord::wall_work, "J", Cadence::kEnergy, Width::kOne},
    {"energy/dissipated_dashpot", &RunRecord::dissipated_dashpot, "J", Cadence::kEnergy, Width::kOne},
    {"energy/dissipated_sliding", &RunRecord::dissipated_sliding, "J", Cadence::kEnergy, Width::kOne},
    {"probes/time", &RunRecord::probe_time, "s", Cadence::kProbe, Width::kOne},
    {"probes/wall_stress", &RunRecord::wall_stress, "Pa", Cadence::kProbe, Width::kWalls},
    {"probes/wall_position", &RunRecord::wall_position, "m", Cadence::kProbe, Width::kWalls},
    {"probes/layer_stress", &RunRecord::layer_stress, "Pa", Cadence::kProbe, Width::kSlabs6},
    {"probes/layer_displacement", &RunRecord::layer_displacement, "m", Cadence::kProbe, Width::kSlabs3},
    {"probes/layer_velocity", &RunRecord::layer_velocity, "m/s", Cadence::kProbe, Width::kSlabs3},
    {"probes/layer_angular_velocity", &RunRecord::layer_angular_velocity, "rad/s", Cadence::kProbe, Width::kSlabs3}};

/// The snapshot series (dem/snapshots.h), one dataset each under record/snapshots/; `width` values per
/// particle and snapshot (0: one value per snapshot).
struct SnapshotField {
  const char* name;
  std::vector<double> SnapshotRecord::*member;
  const char* units;
  std::size_t width;
};
constexpr SnapshotField kSnapshotSeries[] = {{"time", &SnapshotRecord::time, "s", 0},
                                             {"position", &SnapshotRecord::position, "m", 3},
                                             {"velocity", &SnapshotRecord::velocity, "m/s", 3},
                                             {"angular_velocity", &SnapshotRecord::angular_velocity, "rad/s", 3},
                                             {"displacement", &SnapshotRecord::displacement, "m", 3},
                                             {"stress", &SnapshotRecord::stress, "Pa", 9}};

/// The run's counters, attributes of /run.
struct CountField {
  const char* name;
  std::size_t RunResult::*member;
};
constexpr CountField kCounts[] = {{"n_contacts_initial", &RunResult::n_contacts_initial},
                                  {"n_contacts_min", &RunResult::n_contacts_min},
                                  {"n_contacts_max", &RunResult::n_contacts_max},
                                  {"n_sliding_max", &RunResult::n_sliding_max},
                                  {"n_tension_max", &RunResult::n_tension_max},
                                  {"n_rebuilds", &RunResult::n_rebuilds}};

struct StabilityField {
  const char* name;
  double StabilityReport::*member;
};
constexpr StabilityField kStabilityFields[] = {{"omega_translation", &StabilityReport::omega_translation},
                                               {"omega_rotation", &StabilityReport::omega_rotation},
                                               {"omega_max", &StabilityReport::omega_max},
                                               {"dt_critical", &StabilityReport::dt_critical},
                                               {"dt_critical_undamped", &StabilityReport::dt_critical_undamped},
                                               {"zeta_max", &StabilityReport::zeta_max}};

/// Samples of a series after `steps` steps at cadence `every` (the sample at t = 0 included).
std::size_t n_samples(std::int64_t steps, std::int64_t every) {
  return every > 0 ? static_cast<std::size_t>(steps / every + 1) : 0;
}

std::size_t series_size(const SeriesField& f, const RunSettings& rs, std::size_t n_walls, std::int64_t steps) {
  const std::size_t n = n_samples(steps, f.cadence == Cadence::kEnergy ? rs.energy_every : rs.probe_every);
  switch (f.width) {
    case Width::kWalls: return n * n_walls;
    case Width::kSlabs6: return n * rs.slabs.size() * 6;
    case Width::kSlabs3: return n * rs.slabs.size() * 3;
    default: return n;
  }
}

std::vector<double> components(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < 3; ++d) out[3 * i + static_cast<std::size_t>(d)] = v[i][d];
  return out;
}

void write_vectors(h5::File& f, const std::string& name, const std::vector<Vec3>& v, const std::string& units) {
  f.write(name, components(v), {v.size(), 3}, units);
}

void write_indices(h5::File& f, const std::string& name, const std::vector<std::uint32_t>& v) {
  f.write(name, std::vector<std::int64_t>(v.begin(), v.end()), {v.size()});
}

void write_state(h5::File& f, const System& s) {
  const Particles& P = s.particles;
  f.set_attr("state", "time", s.time);
  f.set_attr("state", "step", static_cast<double>(s.step));
  f.set_attr("state", "wall_work", s.wall_work);
  // The dissipation integral and the dashpot power of the last force pass (the trapezoidal rule's left end).
  f.set_attr("state", "dissipation_dashpot", s.dissipation.dashpot);
  f.set_attr("state", "dissipation_sliding", s.dissipation.sliding);
  f.set_attr("state", "dissipation_power", s.dissipation.power);
  f.write(kState + "particles/radius", P.radius, {P.size()}, "m");
  f.write(kState + "particles/mass", P.mass, {P.size()}, "kg");
  write_vectors(f, kState + "particles/position", P.position, "m");
  write_vectors(f, kState + "particles/velocity", P.velocity, "m/s");
  write_vectors(f, kState + "particles/force", P.force, "N");
  write_vectors(f, kState + "particles/angular_velocity", P.omega, "rad/s");
  write_vectors(f, kState + "particles/torque", P.torque, "N m");
  write_vectors(f, kState + "list/reference", s.list.reference(), "m");
  write_indices(f, kState + "list/first", s.list.first());
  write_indices(f, kState + "list/partner", s.list.partner());
  const auto& sc = s.list.shift_code();
  f.write(kState + "list/shift_code", std::vector<std::int64_t>(sc.begin(), sc.end()), {sc.size()});
  write_vectors(f, kState + "springs/pair", s.pair_spring.list(), "m");
  std::vector<Vec3> wall_springs;
  for (const auto& w : s.wall_spring) wall_springs.insert(wall_springs.end(), w.begin(), w.end());
  write_vectors(f, kState + "springs/wall", wall_springs, "m");
  std::vector<std::int64_t> start{0}, candidates;
  for (const auto& c : s.wall_candidates) {
    candidates.insert(candidates.end(), c.begin(), c.end());
    start.push_back(static_cast<std::int64_t>(candidates.size()));
  }
  f.write(kState + "walls/candidate_start", start, {start.size()});
  f.write(kState + "walls/candidates", candidates, {candidates.size()});
  for (const WallField& w : kWallFields) {
    std::vector<double> v;
    for (const Wall& wall : s.walls) v.push_back(wall.*w.member);
    f.write(kState + "walls/" + w.name, v, {v.size()}, w.units);
  }
  const StepCounters& c = s.counters;
  f.write(kState + "counters", std::vector<std::int64_t>{std::int64_t(c.n_contacts), std::int64_t(c.n_wall_contacts),
                                                         std::int64_t(c.n_sliding), std::int64_t(c.n_tension)}, {4});
}

void write_record(h5::File& f, const RunRecord& r, const RunResult& res, const StabilityReport& st) {
  for (const SeriesField& sf : kSeries) f.write(kRecord + sf.name, r.*sf.member, sf.units);
  write_vectors(f, kRecord + "position0", r.position0, "m");
  for (const SnapshotField& sf : kSnapshotSeries)
    f.write(kRecord + "snapshots/" + sf.name, r.snapshots.*sf.member, sf.units);
  f.set_attr(kRun, "steps_done", static_cast<double>(res.steps_done));
  for (const CountField& c : kCounts) f.set_attr(kRun, c.name, static_cast<double>(res.*c.member));
  f.set_attr(kRun, "energy_static", res.energy_static);
  f.set_attr(kRun, "energy_initial", res.energy_initial);
  for (const StabilityField& sf : kStabilityFields) f.set_attr(kStability, sf.name, st.*sf.member);
}

/// Reads a checkpoint with every dataset and attribute checked (shape, finiteness, range); a misfit is a
/// gw::InputError naming the file and the dataset.
class Reader {
public:
  explicit Reader(const std::string& path) : path_(path), file_(path, h5::File::Mode::kRead) {}

  [[noreturn]] void fail(const std::string& name, const std::string& what) const {
    throw InputError(path_, "", "checkpoint dataset '" + name + "': " + what);
  }

  /// A dataset of `rows` × `cols` finite doubles (cols = 0: 1-D).
  std::vector<double> doubles(const std::string& name, std::size_t rows, std::size_t cols = 0) const {
    if (!file_.exists(name)) fail(name, "missing");
    std::vector<std::size_t> dims;
    std::vector<double> v = file_.read_double(name, &dims);
    const std::vector<std::size_t> want = cols ? std::vector<std::size_t>{rows, cols} : std::vector<std::size_t>{rows};
    if (dims != want) fail(name, "shape " + shape(dims) + ", expected " + shape(want) + " for this scene and step");
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k])) fail(name, "element " + std::to_string(k) + " is not finite");
    return v;
  }
  std::vector<Vec3> vectors(const std::string& name, std::size_t rows) const {
    const std::vector<double> d = doubles(name, rows, 3);
    std::vector<Vec3> out(rows);
    for (std::size_t i = 0; i < rows; ++i) out[i] = Vec3{d[3 * i], d[3 * i + 1], d[3 * i + 2]};
    return out;
  }
  /// A 1-D integer dataset of `n` values (any n when n = SIZE_MAX), each in [0, bound).
  std::vector<std::int64_t> indices(const std::string& name, std::size_t n, std::int64_t bound) const {
    if (!file_.exists(name)) fail(name, "missing");
    std::vector<std::size_t> dims;
    std::vector<std::int64_t> v = file_.read_int(name, &dims);
    if (dims.size() != 1 || (n != SIZE_MAX && dims[0] != n))
      fail(name, "shape " + shape(dims) + ", expected [" + (n == SIZE_MAX ? "n" : std::to_string(n)) + "]");
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v[k] < 0 || v[k] >= bound)
        fail(name, "element " + std::to_string(k) + " = " + std::to_string(v[k]) + " outside [0, " +
                       std::to_string(bound) + ")");
    return v;
  }
  /// A finite numeric attribute.
  double attr(const std::string& object, const std::string& name) const {
    if (!file_.has_attr(object, name)) fail(object + "@" + name, "missing attribute");
    const double v = file_.get_attr_double(object, name);
    if (!std::isfinite(v)) fail(object + "@" + name, "not finite");
    return v;
  }
  /// A whole-number attribute in [lo, hi].
  std::int64_t count(const std::string& object, const std::string& name, double lo, double hi) const {
    const double v = attr(object, name);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(object + "@" + name, std::to_string(v) + " is not a whole number in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "]");
    return static_cast<std::int64_t>(v);
  }
  const h5::File& file() const { return file_; }

private:
  static std::string shape(const std::vector<std::size_t>& d) {
    std::string s = "[";
    for (std::size_t k = 0; k < d.size(); ++k) s += (k ? ", " : "") + std::to_string(d[k]);
    return s + "]";
  }
  std::string path_;
  h5::File file_;
};

void check_header(const Reader& in) {
  const h5::File& f = in.file();
  if (f.get_attr_string_or("/", "format", "") != kFormat) in.fail("/@format", std::string("not \"") + kFormat + "\"");
  const double v = in.attr("/", "checkpoint_version");
  if (v != kCheckpointVersion)
    in.fail("/@checkpoint_version", "version " + std::to_string(v) + ", this dem_run reads version " +
                                        std::to_string(kCheckpointVersion));
}

/// The neighbour list built at the stored reference positions must have the stored pairs, in order.
void restore_list(const Reader& in, System& s) {
  const std::size_t n = s.particles.size();
  s.list.build(in.vectors(kState + "list/reference", n), s.particles.radius, s.box);
  const std::size_t np = s.list.n_pairs();
  const auto first = in.indices(kState + "list/first", np, std::int64_t(n));
  const auto partner = in.indices(kState + "list/partner", np, std::int64_t(n));
  const auto code = in.indices(kState + "list/shift_code", np, 27);
  for (std::size_t k = 0; k < np; ++k)
    if (first[k] != s.list.first()[k] || partner[k] != s.list.partner()[k] || code[k] != s.list.shift_code()[k])
      in.fail(kState + "list/first", "pair " + std::to_string(k) + " differs from the list built at the stored "
                                     "reference positions");
}

void read_walls(const Reader& in, System& s) {
  const std::size_t n = s.particles.size(), nw = s.walls.size();
  const bool fr = !s.wall_spring.empty();
  const std::vector<Vec3> springs = in.vectors(kState + "springs/wall", fr ? nw * n : 0);
  for (std::size_t w = 0; fr && w < nw; ++w)
    s.wall_spring[w].assign(springs.begin() + std::ptrdiff_t(w * n), springs.begin() + std::ptrdiff_t((w + 1) * n));
  const auto start = in.indices(kState + "walls/candidate_start", nw + 1, std::int64_t(nw * n + 1));
  const auto cand = in.indices(kState + "walls/candidates", SIZE_MAX, std::int64_t(n));
  s.wall_candidates.assign(nw, {});
  for (std::size_t w = 0; w < nw; ++w) {
    if (start[w] > start[w + 1] || std::size_t(start[w + 1]) > cand.size())
      in.fail(kState + "walls/candidate_start", "not a non-decreasing list of offsets into walls/candidates");
    s.wall_candidates[w].assign(cand.begin() + start[w], cand.begin() + start[w + 1]);
  }
  for (const WallField& wf : kWallFields) {
    const std::vector<double> v = in.doubles(kState + "walls/" + wf.name, nw);
    for (std::size_t w = 0; w < nw; ++w) s.walls[w].*wf.member = v[w];
  }
}

void read_state(const Reader& in, System& s) {
  Particles& P = s.particles;
  const std::size_t n = P.size();
  if (in.doubles(kState + "particles/radius", n) != P.radius || in.doubles(kState + "particles/mass", n) != P.mass)
    in.fail(kState + "particles/radius", "the radii or masses differ from those of the stored scene");
  s.step = in.count("state", "step", 0, 9.0e15);
  s.time = in.attr("state", "time");
  s.wall_work = in.attr("state", "wall_work");
  s.dissipation = Dissipation{in.attr("state", "dissipation_dashpot"), in.attr("state", "dissipation_sliding"),
                              in.attr("state", "dissipation_power")};
  P.position = in.vectors(kState + "particles/position", n);
  P.velocity = in.vectors(kState + "particles/velocity", n);
  P.force = in.vectors(kState + "particles/force", n);
  P.omega = in.vectors(kState + "particles/angular_velocity", P.omega.size());
  P.torque = in.vectors(kState + "particles/torque", P.torque.size());
  restore_list(in, s);
  const bool fr = s.frictional() && P.has_rotation();
  s.pair_spring.edit() = in.vectors(kState + "springs/pair", fr ? s.list.n_pairs() : 0);
  read_walls(in, s);
  const auto c = in.indices(kState + "counters", 4, std::int64_t(n) * 27 + std::int64_t(s.walls.size() * n) + 1);
  s.counters = StepCounters{std::size_t(c[0]), std::size_t(c[1]), std::size_t(c[2]), std::size_t(c[3])};
}

void read_record(const Reader& in, const System& s, const RunSettings& rs, RunRecord& r, RunResult& res,
                 StabilityReport& st) {
  res = RunResult{};
  res.steps_done = in.count(kRun, "steps_done", 0, double(rs.n_steps));
  for (const CountField& c : kCounts) res.*c.member = std::size_t(in.count(kRun, c.name, 0, 9.0e15));
  res.energy_static = in.attr(kRun, "energy_static");
  res.energy_initial = in.attr(kRun, "energy_initial");
  for (const SeriesField& sf : kSeries)
    r.*sf.member = in.doubles(kRecord + sf.name, series_size(sf, rs, s.walls.size(), res.steps_done));
  r.position0 = in.vectors(kRecord + "position0", s.particles.size());
  // Read only when the scene takes snapshots: a checkpoint written before they existed has none.
  const std::size_t n_snap = n_snapshots(res.steps_done, rs.snapshot_every);
  for (const SnapshotField& sf : kSnapshotSeries)
    if (rs.snapshot_every > 0)
      r.snapshots.*sf.member = in.doubles(kRecord + "snapshots/" + sf.name,
                                          n_snap * (sf.width ? sf.width * s.particles.size() : 1));
  for (const StabilityField& sf : kStabilityFields) st.*sf.member = in.attr(kStability, sf.name);
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointScene& scene, const System& s, const RunRecord& r,
                      const RunResult& res, const StabilityReport& st) {
  TempOutput out(path);
  {
    h5::File f(out.path(), h5::File::Mode::kCreate);
    std::string sets;
    for (const auto& o : scene.overrides) sets += o + "\n";
    write_provenance(f, "dem_run (checkpoint)", scene.file, scene.text, sets);
    f.set_attr("/", "format", kFormat);
    f.set_attr("/", "checkpoint_version", static_cast<double>(kCheckpointVersion));
    f.set_attr("/", "n_overrides", static_cast<double>(scene.overrides.size()));
    for (std::size_t k = 0; k < scene.overrides.size(); ++k)
      f.set_attr("/", "override_" + std::to_string(k), scene.overrides[k]);
    write_state(f, s);
    write_record(f, r, res, st);
    f.close();
  }
  out.commit();
}

CheckpointScene read_checkpoint_scene(const std::string& path) {
  const Reader in(path);
  check_header(in);
  CheckpointScene sc;
  const h5::File& f = in.file();
  if (!f.has_attr("/", "scene_text") || !f.has_attr("/", "scene_file")) in.fail("/@scene_text", "missing attribute");
  sc.file = f.get_attr_string("/", "scene_file");
  sc.text = f.get_attr_string("/", "scene_text");
  const std::int64_t n = in.count("/", "n_overrides", 0, 1e6);
  for (std::int64_t k = 0; k < n; ++k) {
    const std::string name = "override_" + std::to_string(k);
    if (!f.has_attr("/", name)) in.fail("/@" + name, "missing attribute");
    sc.overrides.push_back(f.get_attr_string("/", name));
  }
  return sc;
}

void read_checkpoint(const std::string& path, System& s, const RunSettings& rs, RunRecord& r, RunResult& res,
                     StabilityReport& st) {
  const Reader in(path);
  check_header(in);
  read_state(in, s);
  read_record(in, s, rs, r, res, st);
}

}  // namespace gw::dem
