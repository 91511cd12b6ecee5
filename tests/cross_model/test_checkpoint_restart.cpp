// dem_run interrupted and continued: a run stopped at a checkpoint (or by SIGTERM) and restarted from it
// writes the run file of the uninterrupted run, every dataset equal bit for bit (raw bytes compared with
// ==, no tolerance: the restart must make the same floating-point operations in the same order), and the
// same summary apart from the timing figures. Three kinds of state: a frictional periodic column (pair
// springs, rotations; the seed's Fig. 4, smaller), a frictional column between walls with a skin so thin
// that the list is rebuilt around the checkpoint (wall springs, wall motion, list and wall candidates
// carried over rebuilds), and a random packing (prepared once, through packing.reuse, and read back for
// each run). The checkpoints are taken at steps that are multiples of neither the probe nor the energy
// cadence; the periodic column and the stopped run take particle snapshots, whose XDMF files must agree too.
// A corrupted or mismatched checkpoint is a one-line error naming the file and the dataset.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "tool_run.h"

extern char** environ;

namespace {

const std::string kDemRun = GW_DEM_RUN_EXE, kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";

/// Every dataset of an HDF5 file: its raw bytes in the native type, by path.
using Datasets = std::map<std::string, std::vector<unsigned char>>;

herr_t collect(hid_t group, const char* name, const H5L_info_t*, void* data) {
  const hid_t obj = H5Oopen(group, name, H5P_DEFAULT);
  if (obj < 0) return -1;
  if (H5Iget_type(obj) == H5I_DATASET) {
    const hid_t type = H5Dget_type(obj), native = H5Tget_native_type(type, H5T_DIR_ASCEND), space = H5Dget_space(obj);
    std::vector<unsigned char> bytes(H5Tget_size(native) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!bytes.empty()) H5Dread(obj, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    (*static_cast<Datasets*>(data))[name] = bytes;
    H5Sclose(space), H5Tclose(native), H5Tclose(type);
  }
  H5Oclose(obj);
  return 0;
}

Datasets datasets(const std::string& path) {
  Datasets out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, collect, &out);
  H5Fclose(f);
  return out;
}

/// A root string attribute of a run file (empty when absent).
std::string root_attr(const std::string& path, const std::string& name) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  std::string value;
  if (H5Aexists(f, name.c_str()) > 0) {
    const hid_t a = H5Aopen(f, name.c_str(), H5P_DEFAULT), t = H5Aget_type(a);
    if (H5Tget_class(t) == H5T_STRING) {
      value.resize(H5Tget_size(t));
      H5Aread(a, t, value.data());
      value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    } else {
      double v = 0;
      H5Aread(a, H5T_NATIVE_DOUBLE, &v);
      value = std::to_string(static_cast<long long>(v));
    }
    H5Tclose(t), H5Aclose(a);
  }
  H5Fclose(f);
  return value;
}

nlohmann::json read_json(const std::string& path) {
  nlohmann::json j;
  std::ifstream(path) >> j;
  return j;
}

/// Every dataset of `a` equals the one of `b`, and the summaries agree but for the timing figures.
void require_same_run(const std::string& a, const std::string& b) {
  const Datasets da = datasets(a), db = datasets(b);
  REQUIRE(da.size() > 20);
  for (const auto& [name, bytes] : da) {
    INFO(a << " vs " << b << ": dataset " << name);
    REQUIRE(db.count(name) == 1);
    CHECK(bytes == db.at(name));
  }
  CHECK(da.size() == db.size());
  CHECK(root_attr(a, "steps_done") == root_attr(b, "steps_done"));
  CHECK(root_attr(b, "completed") == "true");
  // The snapshots' XDMF files (output.snapshot_every) are the same text but for the run file they name.
  const auto xdmf = [](const std::string& h5) { return h5.substr(0, h5.size() - 3) + ".xdmf"; };
  std::string xa = gw::test::slurp(xdmf(a));
  CHECK(xa.empty() == gw::test::slurp(xdmf(b)).empty());
  for (std::size_t at; (at = xa.find(a + ":/")) != std::string::npos;) xa.replace(at, a.size(), b);
  CHECK(xa == gw::test::slurp(xdmf(b)));
  nlohmann::json ja = read_json(a + ".json"), jb = read_json(b + ".json");
  for (auto* j : {&ja, &jb})
    for (const char* timing : {"wall_seconds", "ns_per_particle_step", "output", "restarted_after_step"}) j->erase(timing);
  CHECK(ja.dump() == jb.dump());
}

/// The number of elements of a dataset (-1 when absent).
long long n_elements(const std::string& path, const std::string& name) {
  const Datasets d = datasets(path);
  return d.count(name) ? static_cast<long long>(d.at(name).size() / sizeof(double)) : -1;
}

/// Runs `scene` with `sets` to the end, and again with a checkpoint every `every` steps; then continues
/// from the last checkpoint and compares. Returns the full run's summary.
nlohmann::json interrupt_and_compare(const std::string& tag, const std::string& scene, const std::string& sets,
                                     int every) {
  const std::string log = tag + ".log", full = tag + "_full.h5", part = tag + "_part.h5", ck = tag + "_ck.h5",
                    rest = tag + "_restart.h5";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -q " + sets + " -o " + full + " --summary " + full + ".json", log) == 0);
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -q " + sets + " -o " + part + " --checkpoint " + ck +
                                 " --checkpoint-every " + std::to_string(every), log) == 0);
  REQUIRE(gw::test::run_tool(kDemRun + " --restart " + ck + " -q -o " + rest + " --summary " + rest + ".json", log) == 0);
  const int last = (read_json(full + ".json")["n_steps"].get<int>() - 1) / every * every;  // the last checkpoint
  CHECK(read_json(rest + ".json")["restarted_after_step"] == last);
  require_same_run(full, rest);
  return read_json(full + ".json");
}

}  // namespace

TEST_CASE("restart: a frictional periodic column continues bit for bit", "[cross_model][restart]") {
  // 150 steps, probes every 4, energies every 10 and particle snapshots every 7 steps, checkpoints at 39,
  // 78, 117: continued from 117 (the snapshots of steps 0 .. 112 come from the checkpoint).
  const std::string sets = "--set packing.n_x=5 --set packing.n_y=5 --set packing.n_layers=30 --set time.duration=6e-5 "
                           "--set probes.positions=[0.01485,0.03] --set output.snapshot_every=7";
  const nlohmann::json j = interrupt_and_compare("rs_fig4", kScenes + "seed_fig4_periodic.toml", sets, 39);
  CHECK(j["n_steps"] == 150);
  CHECK(n_elements("rs_fig4_restart.h5", "snapshots/time") == 150 / 7 + 1);
}

TEST_CASE("restart: a frictional column between walls continues bit for bit across list rebuilds",
          "[cross_model][restart]") {
  // A skin of 2 nm against a wall step of 200 nm: the list is rebuilt every few steps, so the restart
  // must carry the springs through rebuilds (checkpoints at 53, 106 of 150: probes every 5, energies every 50).
  const std::string sets = "--set packing.n_x=4 --set packing.n_y=4 --set packing.n_layers=20 --set time.duration=6e-5 "
                           "--set material.mu=0.5 --set neighbour.skin=2e-9";
  const nlohmann::json j = interrupt_and_compare("rs_walls", kScenes + "seed_fig3_friction.toml", sets, 53);
  CHECK(j["n_neighbour_builds"].get<int>() > 10);
}

TEST_CASE("restart: a random frictional packing continues bit for bit", "[cross_model][restart][random]") {
  const std::string scene = "rs_random.toml";
  std::ofstream(scene) << "[material]\ndensity = 2000.0\nk_n = 1.0e5\nk_t_ratio = 0.2\ngamma_n = 0.01\nmu = 0.5\n"
                          "[packing]\ntype = \"random\"\nn_particles = 200\nseed = 2\nvolume_fraction0 = 0.3\n"
                          "aspect = [1.0, 1.0, 3.0]\nreuse = \"rs_random_packing.h5\"\n"
                          "[packing.radii]\ndistribution = \"uniform\"\nmin = 0.9e-3\nmax = 1.1e-3\n"
                          "[packing.preparation]\nboundary = \"periodic\"\npressure = 62.0e3\nmu = 0.0\n"
                          "method = \"fire\"\ntol_force = 1.0e-4\n"
                          "[perturbation]\ntype = \"layer_kick\"\nlayer = 0\ndirection = \"z\"\namplitude = 1.0e-4\n"
                          "half_width = 1\n[probes]\nn_slabs = 10\n[neighbour]\nskin = 2.0e-9\n"
                          "[time]\ndt = 4.0e-7\nduration = 6.0e-5\n[output]\nprobe_every = 4\nenergy_every = 10\n";
  const nlohmann::json j = interrupt_and_compare("rs_random", scene, "", 43);
  CHECK(j["n_neighbour_builds"].get<int>() > 0);
}

namespace {

/// Starts dem_run with `args` (stdout and stderr into `log`); returns its pid.
pid_t spawn_dem_run(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_s{kDemRun};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kDemRun.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  return pid;
}

}  // namespace

TEST_CASE("SIGTERM stops dem_run at a step boundary with a valid file and a checkpoint that continues bit for bit",
          "[cross_model][restart][signal]") {
  // 5000 steps of a 750-sphere column (a fraction of a second); the signal goes out once the progress
  // bar has shown the first 0.5 %, so the run is stopped well before its end.
  const std::string scene = kScenes + "seed_fig4_periodic.toml", log = "rs_signal.log";
  const std::vector<std::string> sets{"--set", "packing.n_x=5", "--set", "packing.n_y=5", "--set", "packing.n_layers=30",
                                      "--set", "time.duration=2e-3", "--set", "probes.positions=[0.01485,0.03]",
                                      "--set", "output.snapshot_every=500"};
  std::string set_line;
  for (const auto& s : sets) set_line += " " + s;
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -q" + set_line + " -o rs_sig_full.h5 --summary rs_sig_full.h5.json") == 0);
  std::vector<std::string> args{scene, "-o", "rs_sig.h5", "--checkpoint", "rs_sig_ck.h5", "--progress", "--summary", "rs_sig.json"};
  args.insert(args.end(), sets.begin(), sets.end());
  const pid_t pid = spawn_dem_run(args, log);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (gw::test::slurp(log).find("step ") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(kill(pid, SIGTERM) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  INFO(gw::test::slurp(log));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  // The file is complete up to the step at which the run stopped: series lengths from that step.
  CHECK(root_attr("rs_sig.h5", "completed") == "false");
  const long long steps = std::stoll(root_attr("rs_sig.h5", "steps_done"));
  CHECK(steps > 0);
  CHECK(steps < 5000);
  CHECK(n_elements("rs_sig.h5", "probes/time") == steps / 4 + 1);
  CHECK(n_elements("rs_sig.h5", "energy/time") == steps / 10 + 1);
  // The snapshots' XDMF file lists the snapshots taken up to there, and no more.
  CHECK(n_elements("rs_sig.h5", "snapshots/time") == steps / 500 + 1);
  const std::string xdmf = gw::test::slurp("rs_sig.xdmf");
  std::size_t n_grids = 0;
  for (std::size_t at = 0; (at = xdmf.find("<Grid Name=\"snapshot_", at)) != std::string::npos; ++at) ++n_grids;
  CHECK(n_grids == std::size_t(steps / 500 + 1));
  const nlohmann::json j = read_json("rs_sig.json");
  CHECK(j["completed"] == false);
  CHECK(j["n_steps"] == steps);
  CHECK(j["stop_signal"] == SIGTERM);
  REQUIRE(gw::test::run_tool(kDemRun + " --restart rs_sig_ck.h5 -q -o rs_sig_rest.h5 --summary rs_sig_rest.h5.json") == 0);
  require_same_run("rs_sig_full.h5", "rs_sig_rest.h5");
}

TEST_CASE("restart: a truncated, mismatched or corrupted checkpoint is a one-line error naming file and dataset",
          "[cross_model][restart]") {
  const std::string scene = kScenes + "seed_fig4_periodic.toml", log = "rs_bad.log";
  const std::string sets = " --set packing.n_x=3 --set packing.n_y=3 --set packing.n_layers=12 --set time.duration=2e-5 "
                           "--set probes.positions=[0.005,0.01]";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -q" + sets + " -o rs_bad.h5 --checkpoint rs_bad_ck.h5 "
                                 "--checkpoint-every 7", log) == 0);
  const std::string good = gw::test::slurp("rs_bad_ck.h5");
  REQUIRE(good.size() > 1000);
  auto restart = [&](const std::string& ck) {
    return gw::test::run_tool(kDemRun + " --restart " + ck + " -q -o rs_bad_out.h5", log);
  };
  auto one_line_naming = [&](const std::string& what) {
    const std::string text = gw::test::slurp(log);
    INFO(text);
    CHECK(text.find('\n') == text.size() - 1);
    CHECK(text.find(what) != std::string::npos);
  };
  SECTION("truncated: I/O error") {
    std::ofstream("rs_trunc_ck.h5", std::ios::binary) << good.substr(0, good.size() / 2);
    CHECK(restart("rs_trunc_ck.h5") == 3);
    one_line_naming("rs_trunc_ck.h5");
  }
  SECTION("another version") {
    std::ofstream("rs_ver_ck.h5", std::ios::binary) << good;
    const hid_t f = H5Fopen("rs_ver_ck.h5", H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t a = H5Aopen(f, "checkpoint_version", H5P_DEFAULT);
    const double v = 99;
    H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a), H5Fclose(f);
    CHECK(restart("rs_ver_ck.h5") == 2);
    one_line_naming("rs_ver_ck.h5");
    one_line_naming("checkpoint_version");
  }
  SECTION("a dataset of the wrong shape") {
    std::ofstream("rs_shape_ck.h5", std::ios::binary) << good;
    const hid_t f = H5Fopen("rs_shape_ck.h5", H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "state/particles/velocity", H5P_DEFAULT);
    const hsize_t n = 3;
    const double v[3] = {0, 0, 0};
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(f, "state/particles/velocity", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(ds), H5Sclose(space), H5Fclose(f);
    CHECK(restart("rs_shape_ck.h5") == 2);
    one_line_naming("rs_shape_ck.h5");
    one_line_naming("state/particles/velocity");
  }
  SECTION("--set on a restart") {
    CHECK(gw::test::run_tool(kDemRun + " --restart rs_bad_ck.h5 -q -o rs_bad_out.h5 --set time.duration=1", log) == 2);
    one_line_naming("--set");
  }
}
