// The particle snapshots as ParaView reads them: dem_run's run.xdmf opened by the XDMF library (Xdmf3,
// the library behind ParaView's XDMF readers; Debian's libxdmf-dev, its OpenMPI build, on the project's
// HDF5), every grid's time, point coordinates, Polyvertex cells and attributes read through it, and
// compared with the datasets dem_run wrote into run.h5, read with the project's own reader. The values
// must be equal bit for bit (==): both readers return the stored doubles, no arithmetic in between.
// The XDMF and HDF5 files are moved to another directory first: the XDMF names run.h5 relative to itself.
// A sweep writes one XDMF per value, naming its group; a new run onto the same output removes the XDMF
// files of an earlier one that it did not write. And the particle stresses are the slab probes'
// per-particle sums: over a slab they add up to its probe stress (with the kinetic part from the snapshot
// velocities).
#include <catch2/catch.hpp>

#include <XdmfAttribute.hpp>
#include <XdmfDomain.hpp>
#include <XdmfGeometry.hpp>
#include <XdmfGridCollection.hpp>
#include <XdmfReader.hpp>
#include <XdmfTime.hpp>
#include <XdmfTopology.hpp>
#include <XdmfTopologyType.hpp>
#include <XdmfUnstructuredGrid.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "common/h5_file.h"
#include "tool_run.h"

namespace {

const std::string kDemRun = GW_DEM_RUN_EXE, kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";

/// The values of an XDMF array, read from its heavy data.
template <class Item>
std::vector<double> values(const shared_ptr<Item>& item) {
  item->read();
  std::vector<double> v(item->getSize());
  for (unsigned k = 0; k < v.size(); ++k) v[k] = item->template getValue<double>(k);
  return v;
}

/// Every grid of the temporal collection in `xdmf` against the datasets under `group` of `h5`.
void compare(const std::string& xdmf, const gw::h5::File& h5, const std::string& group) {
  const auto domain = shared_dynamic_cast<XdmfDomain>(XdmfReader::New()->read(xdmf));
  REQUIRE(domain);
  REQUIRE(domain->getNumberGridCollections() == 1);
  const auto series = domain->getGridCollection(0);
  CHECK(series->getType() == XdmfGridCollectionType::Temporal());
  const std::vector<double> time = h5.read_double(group + "snapshots/time"), radius = h5.read_double(group + "snapshots/radius");
  const std::size_t n = radius.size();
  REQUIRE(series->getNumberUnstructuredGrids() == time.size());
  for (unsigned k = 0; k < time.size(); ++k) {
    const auto grid = series->getUnstructuredGrid(k);
    char name[32];
    std::snprintf(name, sizeof name, "snapshots/%06u/", k);
    const std::string p = group + name;
    INFO(xdmf << ": grid " << k);
    CHECK(grid->getTime()->getValue() == time[k]);
    CHECK(grid->getTopology()->getType() == XdmfTopologyType::Polyvertex());
    CHECK(grid->getTopology()->getNumberElements() == n);
    CHECK(grid->getGeometry()->getNumberPoints() == n);
    CHECK(values(grid->getGeometry()) == h5.read_double(p + "position"));
    REQUIRE(grid->getNumberAttributes() == 6);
    for (const char* field : {"velocity", "angular_velocity", "displacement", "stress", "rank"}) {
      INFO(field);
      REQUIRE(grid->getAttribute(field));
      CHECK(values(grid->getAttribute(field)) == h5.read_double(p + field));
    }
    CHECK(values(grid->getAttribute("radius")) == radius);
    CHECK(grid->getAttribute("stress")->getType() == XdmfAttributeType::Tensor());
  }
}

}  // namespace

TEST_CASE("XDMF snapshots read by the XDMF library equal run.h5's datasets", "[cross_model][snapshots]") {
  // 200 steps (8e-5 s of 4e-7 s) of a 320-sphere frictional periodic column (rotations, springs: every
  // field non-zero), snapshots every 30 steps (7, t = 0 included).
  const std::string sets = " --set packing.n_x=4 --set packing.n_y=4 --set packing.n_layers=20 --set time.duration=8e-5 "
                           "--set probes.positions=[0.005,0.01] --set output.snapshot_every=30";
  std::remove("xdmf_moved/xs.h5"), std::remove("xdmf_moved/xs.xdmf");
  REQUIRE(gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig4_periodic.toml -q" + sets + " -o xs.h5", "xdmf_snap.log") == 0);
  ::mkdir("xdmf_moved", 0755);
  REQUIRE(std::rename("xs.h5", "xdmf_moved/xs.h5") == 0);
  REQUIRE(std::rename("xs.xdmf", "xdmf_moved/xs.xdmf") == 0);
  const gw::h5::File h5("xdmf_moved/xs.h5", gw::h5::File::Mode::kRead);
  CHECK(h5.read_double("snapshots/time").size() == 7);
  // The stress is not trivially zero: the column is compressed.
  const std::vector<double> stress = h5.read_double("snapshots/000003/stress");
  CHECK(stress[8] > 0);
  compare("xdmf_moved/xs.xdmf", h5, "");
}

TEST_CASE("a sweep writes one XDMF file per value, over its group", "[cross_model][snapshots]") {
  const std::string sets = " --set packing.n_x=3 --set packing.n_y=3 --set packing.n_layers=12 --set time.duration=2e-5 "
                           "--set probes.positions=[0.005,0.01] --set output.snapshot_every=20";
  REQUIRE(gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig4_periodic.toml -q" + sets +
                                 " --sweep material.mu=0,0.5 -o xsw.h5", "xdmf_sweep.log") == 0);
  const gw::h5::File h5("xsw.h5", gw::h5::File::Mode::kRead);
  compare("xsw_sweep_000.xdmf", h5, "sweep/000/");
  compare("xsw_sweep_001.xdmf", h5, "sweep/001/");
}

TEST_CASE("a new run onto the same output leaves none of an earlier run's XDMF files behind", "[cross_model][snapshots]") {
  // A sweep of two values with snapshots, then a sweep of one value, then a run without snapshots: each
  // XDMF file the newer run did not write names datasets its run file no longer has, and must be gone.
  const std::string base = kDemRun + " " + kScenes + "seed_fig4_periodic.toml -q --set packing.n_x=3 --set packing.n_y=3 "
                           "--set packing.n_layers=12 --set time.duration=2e-5 --set probes.positions=[0.005,0.01]";
  auto exists = [](const char* path) {
    struct stat st {};
    return ::stat(path, &st) == 0;
  };
  const std::string snaps = " --set output.snapshot_every=20";
  REQUIRE(gw::test::run_tool(base + snaps + " --sweep material.mu=0,0.5 -o xstale.h5", "xstale_1.log") == 0);
  REQUIRE(exists("xstale_sweep_000.xdmf"));
  REQUIRE(exists("xstale_sweep_001.xdmf"));
  REQUIRE(gw::test::run_tool(base + snaps + " --sweep material.mu=0.5 -o xstale.h5", "xstale_2.log") == 0);
  CHECK_FALSE(exists("xstale_sweep_001.xdmf"));
  compare("xstale_sweep_000.xdmf", gw::h5::File("xstale.h5", gw::h5::File::Mode::kRead), "sweep/000/");
  REQUIRE(gw::test::run_tool(base + snaps + " -o xstale.h5", "xstale_3.log") == 0);
  CHECK_FALSE(exists("xstale_sweep_000.xdmf"));
  REQUIRE(exists("xstale.xdmf"));
  REQUIRE(gw::test::run_tool(base + " -o xstale.h5", "xstale_4.log") == 0);
  CHECK_FALSE(exists("xstale.xdmf"));
}

TEST_CASE("the snapshots' particle stresses sum to the slab probes' stress", "[cross_model][snapshots]") {
  // The particle stress is the slab probes' per-particle contact sum over the particle's volume: so on a
  // step that is both a snapshot (every 40) and a probe step (every 4), (1/V_slab) [sum over the slab's
  // particles of sigma_p V_p + m (v - v_mean)(v - v_mean)] is the probe's sigma_zz. The two sums add the
  // same terms in another order, and sigma_p V_p undoes a division: 1e-12 of the largest layer stress
  // covers that round-off (a few ulps per term, 80 particles per slab), far below any physics.
  const std::string sets = " --set packing.n_x=4 --set packing.n_y=4 --set packing.n_layers=20 --set time.duration=8e-5 "
                           "--set probes.positions=[0.005,0.01] --set output.snapshot_every=40";
  REQUIRE(gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig4_periodic.toml -q" + sets + " -o xst.h5", "xst.log") == 0);
  const gw::h5::File h5("xst.h5", gw::h5::File::Mode::kRead);
  const std::vector<double> lo = h5.get_attr_doubles("box", "lo"), hi = h5.get_attr_doubles("box", "hi");
  const double area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
  const std::vector<double> z = h5.read_double("probes/layers/z"), th = h5.read_double("probes/layers/thickness");
  const std::vector<double> probe_t = h5.read_double("probes/time"), layer = h5.read_double("probes/layers/stress");
  const std::vector<double> snap_t = h5.read_double("snapshots/time"), a = h5.read_double("snapshots/radius");
  const std::vector<double> m = h5.read_double("particles/mass");
  const std::size_t n_l = z.size(), n = a.size();
  double scale = 0;
  for (double v : layer) scale = std::max(scale, std::abs(v));
  REQUIRE(snap_t.size() == 6);
  for (std::size_t k = 0; k < snap_t.size(); ++k) {
    const std::size_t i_probe = 10 * k;  // step 40 k is probe sample 40 k / 4
    REQUIRE(probe_t[i_probe] == snap_t[k]);
    char name[32];
    std::snprintf(name, sizeof name, "snapshots/%06zu/", k);
    const std::vector<double> x = h5.read_double(std::string(name) + "position"),
                              v = h5.read_double(std::string(name) + "velocity"),
                              sigma = h5.read_double(std::string(name) + "stress");
    for (std::size_t l = 0; l < n_l; ++l) {
      double contact = 0, count = 0, v_sum = 0, kinetic = 0;
      std::vector<std::size_t> in;
      for (std::size_t p = 0; p < n; ++p)
        if (x[3 * p + 2] >= z[l] - 0.5 * th[l] && x[3 * p + 2] < z[l] + 0.5 * th[l]) in.push_back(p);
      for (std::size_t p : in) {
        contact += sigma[9 * p + 8] * (4.0 / 3.0 * M_PI * a[p] * a[p] * a[p]);  // zz
        count += 1, v_sum += v[3 * p + 2];
      }
      for (std::size_t p : in) kinetic += m[p] * std::pow(v[3 * p + 2] - v_sum / count, 2);
      INFO("snapshot " << k << ", slab " << l << " (" << in.size() << " particles)");
      CHECK(in.size() == 16);  // one FCC layer of 4 x 4
      const double from_snapshots = (contact + kinetic) / (th[l] * area);
      CHECK(std::abs(from_snapshots - layer[(i_probe * n_l + l) * 6 + 2]) <= 1e-12 * scale);
    }
  }
}
