/// continuum.snapshot_every: continuum_wave's ParaView field files (<out>.pvd, <out>_fields/*.pvtu and
/// their .vtu pieces) read back with VTK (Debian's python3-vtk9, read_field_files.py beside this file),
/// and the fields at the probe planes equal the run's own probe series in continuum.h5 (the column is
/// laterally uniform, so the field at a plane is its plane average; the script's docstring justifies its
/// 1e-5 tolerance: deal.II writes float32). Two outputs: the 1-D plane-wave column (p = 4, written as
/// linear segments through p + 1 points per element, the probe planes on those points) and the resolved
/// 3-D column (p = 2, Lagrange hexahedra of degree 2, planes inside elements), the latter under
/// `mpirun -np 2` when it is there (a .vtu per rank named by the .pvtu). A shorter run onto the same output
/// leaves none of the earlier run's later frames, a run without frames none of its series, and an output name with &, < and " gives a .pvd that an
/// XML parser reads.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

const std::string kExe = GW_CONTINUUM_WAVE_EXE;
const std::string kScene = std::string(GW_SOURCE_DIR) + "/tests/verification/continuum/column_isotropic.toml";
const std::string kReader = "/usr/bin/python3 " + std::string(GW_SOURCE_DIR) + "/tests/verification/continuum/read_field_files.py";

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

/// The isotropic test column with the mesh given by its element count, written to `path`.
void write_column_scene(const std::string& path) {
  std::string scene = slurp(kScene);
  const std::size_t at = scene.find("nodes_per_wavelength = 10");
  REQUIRE(at != std::string::npos);
  scene.replace(at, 25, "elements_per_length = 40");
  std::ofstream(path) << scene;
}

/// The number of frames a .pvd names.
std::size_t n_datasets(const std::string& pvd) {
  const std::string text = slurp(pvd);
  std::size_t n = 0;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("field files of the 1-D column read by VTK equal the probe series", "[continuum][app][fields]") {
  // 40 elements of h = 0.025 m (p = 4: patch points every h/4); the planes at 9.5 h, 20.25 h, 30.75 h lie on
  // patch points inside elements (where the stress is continuous). A frame every 40 steps (the reader
  // checks their number against the probe samples').
  write_column_scene("ff1.toml");
  const std::string sets = " -q --set time.duration=0.3 --set continuum.snapshot_every=40 "
                           "--set probes.positions=[0.2375,0.50625,0.76875]";
  REQUIRE(run(kExe + " ff1.toml" + sets + " -o ff1.h5 > ff1.log 2>&1") == 0);
  CHECK(exists("ff1_fields/fields_000000.0.vtu"));
  REQUIRE(run(kReader + " ff1.pvd ff1.h5 40 x > ff1_read.log 2>&1") == 0);
  INFO(slurp("ff1_read.log"));
  CHECK(slurp("ff1_read.log").find("frames ") != std::string::npos);
}

TEST_CASE("a shorter run onto the same output leaves none of the earlier run's later frames", "[continuum][app][fields]") {
  // The 1-D column onto one output: frames every 40 steps, then every 80 (about half as many), then none.
  // Afterwards the directory holds exactly the frames the new .pvd names, and the files whose names the
  // tool does not write (a note, a copy of a frame under another name) are still there.
  write_column_scene("ffs.toml");
  const std::string base = kExe + " ffs.toml -q --set time.duration=0.3 --set probes.positions=[0.2375,0.50625,0.76875]";
  REQUIRE(run(base + " --set continuum.snapshot_every=40 -o ffs.h5 > ffs1.log 2>&1") == 0);
  const std::size_t n_long = n_datasets("ffs.pvd");
  REQUIRE(n_long > 4);
  std::ofstream("ffs_fields/notes.txt") << "mine\n";
  std::ofstream("ffs_fields/fields_000003.pvtu.orig") << slurp("ffs_fields/fields_000003.pvtu");
  REQUIRE(run(base + " --set continuum.snapshot_every=80 -o ffs.h5 > ffs2.log 2>&1") == 0);
  const std::size_t n_short = n_datasets("ffs.pvd");
  REQUIRE(n_short < n_long);
  for (std::size_t k = 0; k < n_long; ++k) {
    char name[48];
    std::snprintf(name, sizeof name, "ffs_fields/fields_%06zu", k);
    INFO(name);
    CHECK(exists(name + std::string(".pvtu")) == (k < n_short));
    CHECK(exists(name + std::string(".0.vtu")) == (k < n_short));
  }
  CHECK(exists("ffs_fields/notes.txt"));
  CHECK(exists("ffs_fields/fields_000003.pvtu.orig"));
  REQUIRE(run(kReader + " ffs.pvd ffs.h5 80 x > ffs_read.log 2>&1") == 0);
  // A run without frames: the earlier series would pass for its own, so it goes, the files not the tool's
  // stay, and the directory goes too once nothing else is in it.
  REQUIRE(run(base + " -o ffs.h5 > ffs3.log 2>&1") == 0);
  CHECK_FALSE(exists("ffs.pvd"));
  CHECK_FALSE(exists("ffs_fields/fields_000000.pvtu"));
  CHECK_FALSE(exists("ffs_fields/fields_000000.0.vtu"));
  CHECK(exists("ffs_fields/notes.txt"));
  REQUIRE(std::remove("ffs_fields/notes.txt") == 0);
  REQUIRE(std::remove("ffs_fields/fields_000003.pvtu.orig") == 0);
  REQUIRE(run(base + " --set continuum.snapshot_every=80 -o ffs.h5 > ffs4.log 2>&1") == 0);
  REQUIRE(exists("ffs.pvd"));
  REQUIRE(run(base + " -o ffs.h5 > ffs5.log 2>&1") == 0);
  CHECK_FALSE(exists("ffs.pvd"));
  struct stat st {};
  CHECK(::stat("ffs_fields", &st) != 0);
}

TEST_CASE("an output name with XML's special characters gives a .pvd that parses", "[continuum][app][fields]") {
  // The .pvd names each frame by the directory named after the output: &, < and " must be escaped there.
  // The reader parses the .pvd as XML and opens every frame it names.
  write_column_scene("ffx.toml");
  const std::string out = "ff&x<y\"z";
  REQUIRE(run(kExe + " ffx.toml -q --set time.duration=0.1 --set continuum.snapshot_every=40 "
              "--set probes.positions=[0.2375,0.50625,0.76875] -o '" + out + ".h5' > ffx.log 2>&1") == 0);
  CHECK(slurp(out + ".pvd").find("file=\"ff&amp;x&lt;y&quot;z_fields/fields_000000.pvtu\"") != std::string::npos);
  REQUIRE(run(kReader + " '" + out + ".pvd' '" + out + ".h5' 40 x > ffx_read.log 2>&1") == 0);
  INFO(slurp("ffx_read.log"));
  CHECK(slurp("ffx_read.log").find("frames ") != std::string::npos);
}

TEST_CASE("field files of the 3-D column (Lagrange cells, one piece per rank) read by VTK equal the probes",
          "[continuum][app][fields][mpi]") {
  const std::string sets = " -q --set continuum.lateral=resolved --set continuum.degree=2 --set time.duration=0.3 "
                           "--set continuum.snapshot_every=40 --set probes.positions=[0.2345,0.5123,0.7789]";
  // As in test_continuum_wave_app.cpp: a clean environment for the child mpirun, allowed as root (CI).
  const char* path = std::getenv("PATH");
  const bool mpi = run("command -v mpirun > /dev/null") == 0;
  const std::string launcher = mpi ? "env -i PATH='" + std::string(path ? path : "/usr/bin:/bin") +
                                         "' OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 "
                                   : "";
  if (!mpi) WARN("mpirun not found: the 3-D field files are written by one rank");
  REQUIRE(run(launcher + kExe + " " + kScene + sets + " -o ff3.h5 > ff3.log 2>&1") == 0);
  const std::string record = slurp("ff3_fields/fields_000000.pvtu");
  CHECK(record.find("fields_000000.0.vtu") != std::string::npos);
  CHECK((record.find("fields_000000.1.vtu") != std::string::npos) == mpi);
  REQUIRE(run(kReader + " ff3.pvd ff3.h5 40 z 0.0311 0.0622 > ff3_read.log 2>&1") == 0);
  INFO(slurp("ff3_read.log"));
  CHECK(slurp("ff3_read.log").find("type 72") != std::string::npos);  // VTK_LAGRANGE_HEXAHEDRON
}
