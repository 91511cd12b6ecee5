#include "tests/fuzz/fuzz_targets.h"

#include <hdf5.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "analysis/fabric.h"
#include "analysis/probe_series.h"
#include "analysis/stiffness_reader.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/scene.h"
#include "common/continuum_schema.h"
#include "continuum/column_setup.h"
#include "dem/scene_setup.h"

namespace gw::fuzz {
namespace {

/// Memory a fuzzed scene may ask for [bytes]: 1000 spheres at the estimate of dem/scene_setup.h, so that
/// one execution stays within milliseconds and far below libFuzzer's 2 GB RSS limit.
constexpr double kSceneMemory = 1000.0 * dem::kBytesPerParticle;

/// HDF5 keeps freed blocks on free lists, up to 1 MB per list by default; larger blocks (the metadata
/// cache of every opened file) go back to malloc and come fresh from the kernel at the next open, which
/// under ASan costs a page fault per page. Unlimited lists reuse them: the same work, several times faster.
const bool kFreeListsKept = H5set_free_list_limits(-1, -1, -1, -1, -1, -1) >= 0;

/// Runs `f`; the project's reported errors are the expected outcome of bad input, anything else escapes.
template <class F>
void expect_reported(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const IoError&) {
  } catch (const NumericalError&) {
  }
}

/// The "#set key=value" comment lines of a fuzzed scene, as --set overrides.
std::vector<std::string> overrides_in(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 5, "#set ") == 0) out.push_back(line.substr(5));
  return out;
}

/// A periodic column whose material comes from the stiffness file under test.
const char* const kColumnScene = R"(
material.density = 2000.0
packing.radius = 0.001
packing.n_layers = 20
boundary.z = "periodic"
perturbation.type = "layer_shift"
perturbation.amplitude = 1e-8
time.duration = 1e-4
)";

/// Every HDF5 object an entry function opened must be closed when it returns: the project's own handle
/// leaks are caught here, since the leak checker is told to ignore allocations made inside libhdf5
/// (tests/fuzz/lsan.supp: HDF5 1.10 loses a block when H5Fopen fails on a corrupt file).
void expect_all_closed(const char* target) {
  const ssize_t open = H5Fget_obj_count(static_cast<hid_t>(H5F_OBJ_ALL), H5F_OBJ_ALL);
  if (open != 0) {
    std::fprintf(stderr, "fuzz target %s left %zd HDF5 objects open\n", target, open);
    std::abort();
  }
}

}  // namespace

int scene(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> sets = overrides_in(text);
  expect_reported([&] {
    Scene sc = Scene::from_string(text, "fuzz.toml", sets);
    if (sc.has("packing.file")) return;  // a packing read from disk is not part of this in-memory target
    dem::System s;
    dem::RunSettings rs;
    dem::SetupLimits limits;
    limits.memory_bytes = kSceneMemory;
    limits.prepare = false;
    dem::setup_from_scene(sc, s, rs, limits);
  });
  expect_reported([&] {
    Scene sc = Scene::from_string(text, "fuzz.toml", sets);
    continuum::column_from_scene(sc, nullptr, "relaxed");
    continuum::check_continuum_keys(sc);
  });
  return 0;
}

int run_h5(const std::uint8_t* data, std::size_t size) {
  expect_reported([&] {
    const h5::File f("fuzz_run.h5", data, size);
    expect_reported([&] { analysis::read_probe_series(f); });
    expect_reported([&] { analysis::read_probe_series(f, "sweep/000"); });
    expect_reported([&] { analysis::read_fabric(f); });
  });
  expect_all_closed("run_h5");
  return 0;
}

int stiffness_h5(const std::uint8_t* data, std::size_t size) {
  expect_reported([&] {
    const h5::File f("fuzz_stiffness.h5", data, size);
    expect_reported([&] { analysis::read_stiffness_summary(f); });
    for (const char* tensor : {"relaxed", "affine"})
      expect_reported([&] {
        Scene sc = Scene::from_string(kColumnScene, "column.toml");
        continuum::column_from_scene(sc, &f, tensor, continuum::ViscositySource::kFromStiffness);
      });
  });
  expect_all_closed("stiffness_h5");
  return 0;
}

int continuum_h5(const std::uint8_t* data, std::size_t size) {
  expect_reported([&] {
    const h5::File f("fuzz_continuum.h5", data, size);
    // wave_report's reads of the model (the box, the mesh, the material) before its probe series.
    expect_reported([&] { continuum_h5::read_model(f); });
    expect_reported([&] { fabric_h5::read_box(f); });
    const analysis::ProbeSeries p = analysis::read_probe_series(f);
    for (auto field : {analysis::ProbeField::kStress, analysis::ProbeField::kDisplacement})
      expect_reported([&] { analysis::layer_signals(p, field, p.axis); });
  });
  expect_all_closed("continuum_h5");
  return 0;
}

Entry entry(const std::string& name) {
  if (name == "scene") return &scene;
  if (name == "run_h5") return &run_h5;
  if (name == "stiffness_h5") return &stiffness_h5;
  if (name == "continuum_h5") return &continuum_h5;
  return nullptr;
}

}  // namespace gw::fuzz
