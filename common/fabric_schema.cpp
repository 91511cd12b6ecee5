/// \file fabric_schema.cpp
/// See fabric_schema.h.
#include "common/fabric_schema.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/dataset_reads.h"
#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::fabric_h5 {
namespace {

/// Column `name` of `n` rows (`width` 0: one value per row, else n x width), every entry finite.
std::vector<double> column(const h5::File& f, const char* name, std::size_t n, std::size_t width = 0) {
  return h5::read_finite(f, name, width ? std::vector<std::size_t>{n, width} : std::vector<std::size_t>{n});
}

/// Throws for the first entry of `v` that fails `ok`, saying what is allowed.
template <class Ok>
void require_each(const h5::File& f, const char* name, const std::vector<double>& v, Ok ok, const char* allowed) {
  const auto bad = std::find_if_not(v.begin(), v.end(), ok);
  if (bad == v.end()) return;
  char msg[200];
  std::snprintf(msg, sizeof msg, "row %td: %.6g (allowed: %s)", bad - v.begin(), *bad, allowed);
  throw InputError(f.path(), name, msg);
}

std::vector<double> stiffness(const h5::File& f, const char* name, std::size_t n, bool positive) {
  std::vector<double> v = column(f, name, n);
  if (positive) require_each(f, name, v, [](double x) { return x > 0; }, "> 0 N/m");
  else require_each(f, name, v, [](double x) { return x >= 0; }, ">= 0 N/m");
  return v;
}

std::vector<double> dashpot(const h5::File& f, const char* name, std::size_t n) {
  std::vector<double> v = column(f, name, n);
  require_each(f, name, v, [](double x) { return x >= 0; }, ">= 0 kg/s");
  return v;
}

std::vector<std::uint8_t> flags(const h5::File& f, const char* name, std::size_t n) {
  const std::vector<double> v = column(f, name, n);
  require_each(f, name, v, [](double x) { return x == 0 || x == 1; }, "0 or 1");
  return std::vector<std::uint8_t>(v.begin(), v.end());
}

/// Unit normals (n x 3) to 1e-6; with `along_axis`, along a box axis (to 1e-9, as the DEM writes them).
std::vector<double> normals(const h5::File& f, const char* name, std::size_t n, bool along_axis) {
  std::vector<double> v = column(f, name, n, 3);
  for (std::size_t r = 0; r < n; ++r) {
    const double x = v[3 * r], y = v[3 * r + 1], z = v[3 * r + 2];
    const double largest = std::max({std::abs(x), std::abs(y), std::abs(z)});
    if (std::abs(std::hypot(x, y, z) - 1.0) > 1e-6 || (along_axis && largest < 1.0 - 1e-9))
      throw InputError(f.path(), name, "row " + std::to_string(r) + ": not a unit vector" +
                                           (along_axis ? " along a box axis" : "") + " (allowed: |n| = 1 to 1e-6)");
  }
  return v;
}

/// Attribute `kMaterial.name`, 0 when absent; finite and >= 0.
double material_attr(const h5::File& f, const char* name, const char* units) {
  if (!f.exists(kMaterial) || !f.has_attr(kMaterial, name)) return 0.0;
  const double v = f.get_attr_double(kMaterial, name);
  if (std::isfinite(v) && v >= 0) return v;
  char msg[160];
  std::snprintf(msg, sizeof msg, "%.6g%s%s (allowed: 0 <= %s < inf)", v, *units ? " " : "", units, name);
  throw InputError(f.path(), std::string(kMaterial) + "." + name, msg);
}

}  // namespace

PairLaw read_material_law(const h5::File& f) {
  PairLaw law;
  law.k_n = material_attr(f, kMaterialKN, "N/m");
  law.gamma_n = material_attr(f, kMaterialGammaN, "kg/s");
  if (material_attr(f, kMu, "") > 0 && material_attr(f, kMaterialKT, "N/m") > 0) {
    law.k_t = material_attr(f, kMaterialKT, "N/m");
    law.gamma_t = material_attr(f, kMaterialGammaT, "kg/s");
  }
  return law;
}

void write_box(h5::File& f, const Box& b, const std::string& p) {
  f.set_attr(p + kBox, kLo, std::vector<double>(b.lo.begin(), b.lo.end()));
  f.set_attr(p + kBox, kHi, std::vector<double>(b.hi.begin(), b.hi.end()));
  f.set_attr(p + kBox, kPeriodic, std::vector<double>{double(b.periodic[0]), double(b.periodic[1]), double(b.periodic[2])});
}

Box read_box(const h5::File& f, const std::string& prefix) {
  const std::string box = prefix + kBox;
  if (!f.exists(box)) throw InputError(f.path(), box, "group missing: not a run.h5?");
  Box b;
  b.lo = h5::read_point(f, box, kLo);
  b.hi = h5::read_point(f, box, kHi);
  for (int a = 0; a < 3; ++a)
    if (!(b.hi[a] > b.lo[a]))
      throw InputError(f.path(), box + "." + kHi, "must exceed lo on every axis (axis " + std::to_string(a) + ")");
  const std::vector<double> per = f.has_attr(box, kPeriodic) ? f.get_attr_doubles(box, kPeriodic) : std::vector<double>{};
  if (per.size() != 3 || !std::all_of(per.begin(), per.end(), [](double x) { return x == 0 || x == 1; }))
    throw InputError(f.path(), box + "." + kPeriodic, "expected 3 entries, each 0 or 1");
  for (int a = 0; a < 3; ++a) b.periodic[a] = per[a] == 1;
  return b;
}

Particles read_particles(const h5::File& f) {
  Particles p;
  p.radius = h5::read_finite(f, kRadius, {h5::kAnyExtent});
  const std::size_t n = p.size();
  if (n == 0) throw InputError(f.path(), kRadius, "the packing has no particles");
  require_each(f, kRadius, p.radius, [](double x) { return x > 0; }, "> 0 m");
  p.mass = column(f, kMass, n);
  require_each(f, kMass, p.mass, [](double x) { return x > 0; }, "> 0 kg");
  p.position = column(f, kPosition, n, 3);
  return p;
}

void write_wall_planes(h5::File& f, const WallPlanes& w, const std::string& p) {
  const std::size_t n = w.size();
  if (n == 0) return;
  f.write(p + kRunWallPosition0, w.position0, {n}, "m");
  f.write(p + kRunWallPosition, w.position, {n}, "m");
  f.write(p + kRunWallNormal, w.normal, {n, 3}, "1");
  f.set_attr(p + kRunWalls, kNames, h5::join_names(w.names));
}

WallPlanes read_wall_planes(const h5::File& f) {
  WallPlanes w;
  if (!f.exists(kRunWallPosition0)) return w;
  w.position0 = h5::read_finite(f, kRunWallPosition0, {h5::kAnyExtent});
  const std::size_t n = w.size();
  w.position = column(f, kRunWallPosition, n);
  w.normal = normals(f, kRunWallNormal, n, true);
  if (f.has_attr(kRunWalls, kNames)) w.names = h5::read_names(f, kRunWalls, kNames, n, "wall");
  return w;
}

void write_contacts(h5::File& f, const Contacts& c, const std::string& p) {
  const std::size_t n = c.size();
  f.write(p + kI, c.i, {n});
  f.write(p + kJ, c.j, {n});
  f.write(p + kBranch, c.branch, {n, 3}, "m");
  f.write(p + kNormal, c.normal, {n, 3}, "1");
  f.write(p + kOverlap, c.overlap, {n}, "m");
  f.write(p + kFN, c.f_n, {n}, "N");
  f.write(p + kFT, c.f_t, {n, 3}, "N");
  f.write(p + kKN, c.k_n, {n}, "N/m");
  f.write(p + kKT, c.k_t, {n}, "N/m");
  f.write(p + kGammaN, c.gamma_n, {n}, "kg/s");
  f.write(p + kGammaT, c.gamma_t, {n}, "kg/s");
  f.write(p + kSliding, c.sliding, {n});
}

void write_wall_contacts(h5::File& f, const WallContacts& w, const std::string& p) {
  const std::size_t n = w.size();
  f.write(p + kWallParticle, w.particle, {n});
  f.write(p + kWallWall, w.wall, {n});
  f.write(p + kWallNormal, w.normal, {n, 3}, "1");
  f.write(p + kWallOverlap, w.overlap, {n}, "m");
  f.write(p + kWallFN, w.f_n, {n}, "N");
  // Walls reuse the pair law (design.md §3): stiffnesses and dashpots per contact.
  f.write(p + kWallKN, w.k_n, {n}, "N/m");
  f.write(p + kWallKT, w.k_t, {n}, "N/m");
  f.write(p + kWallGammaN, w.gamma_n, {n}, "kg/s");
  f.write(p + kWallGammaT, w.gamma_t, {n}, "kg/s");
  f.write(p + kWallSliding, w.sliding, {n});
}

Contacts read_contacts(const h5::File& f, std::size_t n_particles) {
  Contacts c;
  c.i = h5::read_indices(f, kI, h5::kAnyExtent, n_particles, "particle");
  const std::size_t n = c.i.size();
  c.j = h5::read_indices(f, kJ, n, n_particles, "particle");
  for (std::size_t r = 0; r < n; ++r)
    if (c.i[r] == c.j[r])
      throw InputError(f.path(), kJ, "row " + std::to_string(r) + ": particle " + std::to_string(c.j[r]) +
                                         " in contact with itself (allowed: j != i)");
  c.branch = column(f, kBranch, n, 3);
  for (std::size_t r = 0; r < n; ++r)
    if (c.branch[3 * r] == 0 && c.branch[3 * r + 1] == 0 && c.branch[3 * r + 2] == 0)
      throw InputError(f.path(), kBranch, "row " + std::to_string(r) + ": zero branch vector (allowed: |l| > 0)");
  c.normal = normals(f, kNormal, n, false);
  c.overlap = column(f, kOverlap, n);
  c.f_n = column(f, kFN, n);
  c.f_t = column(f, kFT, n, 3);
  c.k_n = stiffness(f, kKN, n, true);
  c.k_t = stiffness(f, kKT, n, false);
  c.sliding = flags(f, kSliding, n);
  c.has_gamma = f.exists(kGammaN);
  if (c.has_gamma) c.gamma_n = dashpot(f, kGammaN, n), c.gamma_t = dashpot(f, kGammaT, n);
  return c;
}

WallContacts read_wall_contacts(const h5::File& f, std::size_t n_particles, std::size_t n_walls) {
  WallContacts w;
  w.has_k = w.has_gamma = false;
  if (!f.exists(kWallParticle)) return w;
  w.particle = h5::read_indices(f, kWallParticle, h5::kAnyExtent, n_particles, "particle");
  const std::size_t n = w.particle.size();
  w.wall = h5::read_indices(f, kWallWall, n, n_walls, "wall");
  w.normal = normals(f, kWallNormal, n, true);
  w.overlap = column(f, kWallOverlap, n);
  w.f_n = column(f, kWallFN, n);
  w.has_k = f.exists(kWallKN);
  if (w.has_k) w.k_n = stiffness(f, kWallKN, n, true), w.k_t = stiffness(f, kWallKT, n, false), w.sliding = flags(f, kWallSliding, n);
  w.has_gamma = f.exists(kWallGammaN);
  if (w.has_gamma) w.gamma_n = dashpot(f, kWallGammaN, n), w.gamma_t = dashpot(f, kWallGammaT, n);
  return w;
}

}  // namespace gw::fabric_h5
