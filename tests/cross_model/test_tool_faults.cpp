// The tools as a hostile user or a failing machine meets them (README: exit 2 for bad input, 3 for I/O;
// outputs written atomically): file names reach child processes as arguments and never a shell, a
// failed write is an I/O error that leaves neither a corrupt output nor a temporary file behind, and a
// stopped run leaves no temporary file (dem_run: its output up to the stop instead). Every case runs the real executables on tiny inputs.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "analysis/fabric.h"
#include "common/h5_file.h"
#include "tests/h5_unwritten.h"
#include "tool_run.h"

namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";
const std::string kDemRun = GW_DEM_RUN_EXE, kStiffness = GW_STIFFNESS_EXE, kContinuum = GW_CONTINUUM_WAVE_EXE,
                  kReport = GW_WAVE_REPORT_EXE;

/// A fresh empty folder for one test case (removed first if a previous run left it).
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::absolute("faults_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The names in `dir` (files and folders), sorted, space-separated: what a failed check prints.
std::string listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += n + " ";
  return out;
}

/// A run file holding the fabric of the analysis' small regular packing (what stiffness_from_fabric reads).
void write_small_run(const fs::path& path) {
  gw::h5::File f(path.string(), gw::h5::File::Mode::kCreate);
  gw::analysis::write_fabric(f, gw::analysis::regular_layers_fabric({}));
  f.close();
}

/// `command` (one executable and its arguments) run in `dir` with any file it writes limited to `kib`
/// KiB (prlimit counts bytes; the shells' ulimit -f units differ). SIGXFSZ is ignored, as a write onto a
/// full disk fails without a signal: the tool sees the failed write.
std::string limited(const fs::path& dir, int kib, const std::string& command) {
  const std::string bytes = std::to_string(1024 * kib);
  return "cd " + dir.string() + " && trap '' XFSZ && prlimit --fsize=" + bytes + ":" + bytes + " " + command;
}

}  // namespace

TEST_CASE("wave_report: a folder name reaches the plotting script as one argument, never a shell", "[cross_model][faults]") {
  const fs::path dir = scratch("spawn");
  const std::string hostile = "g';touch PWNED;'";
  fs::create_directories(dir / hostile);
  // A stand-in for python that records its arguments, one per line.
  const fs::path fake = dir / "fake_python.sh";
  std::ofstream(fake) << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"" << (dir / "args.txt").string() << "\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const std::string log = (dir / "log").string();
  CHECK(gw::test::run_tool("cd " + dir.string() + " && GW_PYTHON=" + fake.string() + " " + kReport + " --gallery \"" +
                               hostile + "\"", log) == 0);
  INFO(gw::test::slurp(log));
  CHECK_FALSE(fs::exists(dir / "PWNED"));
  const std::string args = gw::test::slurp((dir / "args.txt").string());
  CHECK(args.find("\ngallery\n" + hostile + "\n") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a failed write is an I/O error (3) and leaves no output and no temporary file", "[cross_model][faults]") {
  const fs::path dir = scratch("write");
  write_small_run(dir / "run.h5");
  const std::string log = (dir / "log").string();
  SECTION("stiffness_from_fabric, cut at every size below the whole file") {
    REQUIRE(gw::test::run_tool("cd " + dir.string() + " && " + kStiffness + " run.h5 -o st.h5", log) == 0);
    const auto kib = static_cast<int>(fs::file_size(dir / "st.h5") / 1024);
    fs::remove(dir / "st.h5");
    // Cuts early in the file fail in a dataset; the last few KiB hold the metadata that only the final
    // flush (the close) writes, so those fail there: both ways must end in exit 3 and a clean folder.
    std::vector<int> cuts;
    for (int k = 1; k < kib - 8; k *= 2) cuts.push_back(k);
    for (int k = std::max(1, kib - 8); k < kib; ++k) cuts.push_back(k);
    int n_failed_at_close = 0;
    for (int k : cuts) {
      INFO("file-size limit " << k << " KiB: " << gw::test::slurp(log));
      CHECK(gw::test::run_tool(limited(dir, k, kStiffness + " run.h5 -o st.h5"), log) == 3);
      CHECK(gw::test::slurp(log).find("I/O error") != std::string::npos);
      n_failed_at_close += gw::test::slurp(log).find("cannot write the file completely") != std::string::npos;
      CHECK(listing(dir) == "log run.h5 ");
    }
    CHECK(n_failed_at_close > 0);
  }
  SECTION("dem_run") {
    const std::string sets = " -q --set packing.n_x=4 --set packing.n_y=4 --set packing.n_layers=30 --set time.duration=4e-4";
    CHECK(gw::test::run_tool(limited(dir, 64, kDemRun + " " + kScenes + "seed_fig2_walls.toml -o out.h5" + sets), log) == 3);
    INFO(gw::test::slurp(log));
    CHECK(gw::test::slurp(log).find("I/O error") != std::string::npos);
    CHECK(listing(dir) == "log run.h5 ");
  }
  fs::remove_all(dir);
}

TEST_CASE("concurrent runs onto one output each write their own temporary file", "[cross_model][faults]") {
  const fs::path dir = scratch("concurrent");
  write_small_run(dir / "run.h5");
  std::string cmd = "cd " + dir.string() + " && for k in 1 2 3 4; do (" + kStiffness +
                    " run.h5 -o st.h5 > log$k 2>&1; echo $? > rc$k) & done; wait";
  REQUIRE(gw::test::run_tool(cmd) == 0);
  for (int k = 1; k <= 4; ++k) {
    INFO("run " << k << ": " << gw::test::slurp((dir / ("log" + std::to_string(k))).string()));
    CHECK(gw::test::slurp((dir / ("rc" + std::to_string(k))).string()) == "0\n");
  }
  CHECK(listing(dir) == "log1 log2 log3 log4 rc1 rc2 rc3 rc4 run.h5 st.h5 ");
  const gw::h5::File out((dir / "st.h5").string(), gw::h5::File::Mode::kRead);
  CHECK(out.exists("stiffness/relaxed/C_voigt"));
  fs::remove_all(dir);
}

TEST_CASE("dem_run stopped by SIGTERM or SIGINT leaves no temporary file", "[cross_model][faults]") {
  // One signal: the run stops after its next step and writes its output (README: exit 128 + signal); a
  // second one (the other signal: two of one kind may merge while pending) removes the temporary file and
  // ends the process by that signal, writing nothing.
  for (const int n_signals : {1, 2})
    for (int sig : {SIGTERM, SIGINT}) {
      if (n_signals == 2 && sig == SIGINT) continue;
      INFO("signal " << sig << " sent, " << n_signals << " signals");
      const fs::path dir = scratch("signal");
      const std::string scene = kScenes + "seed_fig2_walls.toml", out = (dir / "run.h5").string();
      std::vector<std::string> args = {kDemRun, scene, "-o", out, "-q", "--set", "time.duration=0.2"};  // ≈ 3 min of run, records within the memory check
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t io;
      posix_spawn_file_actions_init(&io);
      posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
      pid_t pid = 0;
      REQUIRE(posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ) == 0);
      posix_spawn_file_actions_destroy(&io);
      // The temporary file is created before the scene is prepared: wait for it (bounded), then stop the run
      // (the scene's set-up takes far longer than two kill() calls).
      bool seen = false;
      for (int k = 0; k < 3000 && !seen; ++k) {
        for (const auto& e : fs::directory_iterator(dir)) seen |= e.path().filename().string().rfind("run.h5.tmp.", 0) == 0;
        if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      CHECK(seen);
      kill(pid, sig);
      if (n_signals == 2) kill(pid, SIGINT);
      int status = 0;
      REQUIRE(waitpid(pid, &status, 0) == pid);
      if (n_signals == 1) {
        CHECK(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 128 + sig);
        CHECK(listing(dir) == "run.h5 ");
      } else {
        CHECK(WIFSIGNALED(status));
        CHECK((WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT));
        CHECK(listing(dir).empty());
      }
      fs::remove_all(dir);
    }
}

TEST_CASE("a bad command line is bad input (2) for every tool, --help exits 0", "[cross_model][faults]") {
  const std::string log = "faults_cli.log";
  // continuum_wave starts MPI before parsing (about a second): its --help is left to the others' checks.
  for (const std::string& exe : {kDemRun, kStiffness, kContinuum, kReport}) {
    INFO(exe << ": " << gw::test::slurp(log));
    CHECK(gw::test::run_tool(exe + " --no-such-option x", log) == 2);
    CHECK(gw::test::slurp(log).find("no-such-option") != std::string::npos);
    if (exe != kContinuum) CHECK(gw::test::run_tool(exe + " --help", log) == 0);
  }
  CHECK(gw::test::run_tool(kDemRun, log) == 2);             // the scene is required
  CHECK(gw::test::run_tool(kStiffness + " a.h5 b.h5 c.h5", log) == 2);  // one run file only
  CHECK(gw::test::run_tool(kContinuum + " s.toml --tensor bogus", log) == 2);
  std::remove(log.c_str());
}

TEST_CASE("wave_report: an output folder that cannot be made is an I/O error (3) naming it", "[cross_model][faults]") {
  const fs::path dir = scratch("report_out");
  const std::string log = (dir / "log").string(), run = (dir / "run.h5").string();
  REQUIRE(gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig2_walls.toml -o " + run + " -q --set packing.n_x=4 "
                             "--set packing.n_y=4 --set packing.n_layers=30 --set time.duration=4e-4", log) == 0);
  std::ofstream(dir / "a_file") << "not a folder";
  // An existing file, a path through a file, a file system that takes no new folders (even for root).
  for (const std::string& out : {(dir / "a_file").string(), (dir / "a_file/sub").string(), std::string("/proc/gw_report")}) {
    const int code = gw::test::run_tool(kReport + " " + run + " --no-figures -o " + out, log);
    INFO(out << ": " << gw::test::slurp(log));
    CHECK(code == 3);
    CHECK(gw::test::slurp(log).find(out + ": cannot create the report folder") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("wave_report: a run file without /probes/time is bad input (2) naming the file and dataset", "[cross_model][faults]") {
  const fs::path dir = scratch("no_time");
  const std::string run = (dir / "run.h5").string(), log = (dir / "log").string();
  {
    gw::h5::File f(run, gw::h5::File::Mode::kCreate);
    f.write("probes/walls/sigma_n", std::vector<double>(6, 1.0), {3, 2}, "Pa");
    f.set_attr("probes", "axis", "z");
    f.close();
  }
  CHECK(gw::test::run_tool(kReport + " " + run + " --no-figures -o " + (dir / "report").string(), log) == 2);
  INFO(gw::test::slurp(log));
  CHECK(gw::test::slurp(log).find(run) != std::string::npos);
  CHECK(gw::test::slurp(log).find("probes/time") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("wave_report: corrupt files that crash libhdf5's own tools are bad input (2) read from disk", "[cross_model][faults]") {
  // Two fuzzer findings whose object headers point at undefined addresses: h5dump segfaults on both
  // (libhdf5 1.10's metadata accumulator); read through the checked driver they are errors naming the file.
  const fs::path dir = scratch("corrupt_h5");
  const std::string log = (dir / "log").string(), out = " --no-figures -o " + (dir / "report").string();
  const std::string crashes = std::string(GW_SOURCE_DIR) + "/tests/fuzz/crashes/";
  const std::string run = crashes + "../corpus/run_h5/periodic_column.h5";
  const std::string continuum = crashes + "continuum_h5/crash-5de0b3867de19e10d727e28c8a15bbdefda47a8f";
  const std::string stiffness = crashes + "stiffness_h5/crash-ab8359ac38f44741fbf314a9abc16fcc4f94756e";
  for (const std::string& option : {" --continuum " + continuum, " --stiffness " + stiffness}) {
    CHECK(gw::test::run_tool(kReport + " " + run + option + out, log) == 2);
    INFO(gw::test::slurp(log));
    CHECK(gw::test::slurp(log).find("crash-") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("a duration and time step that make no step or too many are refused naming the key (2)", "[cross_model][faults]") {
  const fs::path dir = scratch("steps");
  const std::string log = (dir / "log").string(), out = " -q -o " + (dir / "out.h5").string();
  const std::string dem = kDemRun + " " + kScenes + "seed_fig2_walls.toml" + out +
                          " --set packing.n_x=4 --set packing.n_y=4 --set packing.n_layers=30";
  const std::string cont = kContinuum + " " + GW_SOURCE_DIR + "/tests/verification/continuum/column_isotropic.toml" + out +
                           " --set continuum.degree=2";
  std::string many_planes = "[0.01";
  for (int k = 2; k <= 100; ++k) many_planes += "," + std::to_string(0.01 * k);
  many_planes += "]";
  const std::pair<std::string, std::string> cases[] = {
      {dem + " --set time.duration=1e308", "key 'time.duration'"},
      {dem + " --set time.dt=1e-300", "key 'time.dt'"},
      {dem + " --set time.duration=1e-12", "key 'time.duration'"},  // below dt/2 (the same check in both tools)
      {cont + " --set time.duration=1e308", "key 'time.duration'"},
      {cont + " --set continuum.dt=1e-300", "key 'continuum.dt'"},
      // Within 2^40 steps but beyond the continuum's 1e11 DoF-steps (843 DoFs): these ran for days.
      {"timeout 120 " + cont + " --set time.duration=1e7", "1e+11 DoF-steps"},
      {"timeout 120 " + cont + " --set continuum.dt=1e-9", "key 'continuum.dt'"},
      // Within the DoF-steps, but 8e7 samples of 100 planes need 780 GB: refused before the series grows.
      {"timeout 120 " + cont + " --set time.duration=1e5 --set probes.positions=" + many_planes, "key 'continuum.probe_interval'"},
  };
  for (const auto& [command, key] : cases) {
    const int code = gw::test::run_tool(command, log);
    INFO(command << ": " << gw::test::slurp(log));
    CHECK(code == 2);
    CHECK(gw::test::slurp(log).find(key) != std::string::npos);
    CHECK(gw::test::slurp(log).find("allowed") != std::string::npos);
    CHECK(listing(dir) == "log ");
  }
  fs::remove_all(dir);
}

TEST_CASE("stiffness_from_fabric: indices out of range, absurd sizes and layer ranges are bad input (2)", "[cross_model][faults]") {
  const fs::path dir = scratch("fabric");
  const std::string log = (dir / "log").string(), good = (dir / "good.h5").string(), bad = (dir / "bad.h5").string();
  REQUIRE(gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig2_walls.toml -o " + good + " -q --set packing.n_x=4 "
                             "--set packing.n_y=4 --set packing.n_layers=30 --set time.duration=4e-4", log) == 0);
  /// Copies the good run with entry 0 of `name` set to `value`; returns the exit code on it and checks
  /// that the one-line message names the file and the dataset.
  auto run_with = [&](const std::string& name, double value, const std::string& extra = "") {
    fs::copy_file(good, bad, fs::copy_options::overwrite_existing);
    {
      gw::h5::File f(bad, gw::h5::File::Mode::kAppend);
      std::vector<double> v = f.read_double(name);
      v.at(0) = value;
      f.write(name, v, "1");
      f.close();
    }
    const int code = gw::test::run_tool(kStiffness + " " + bad + " -o " + (dir / "st.h5").string() + extra, log);
    const std::string text = gw::test::slurp(log);
    INFO(name << " = " << value << ": " << text);
    CHECK(text.find(bad + ": key '" + name + "'") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
    return code;
  };
  CHECK(run_with("fabric/walls/wall", -1) == 2);
  CHECK(run_with("fabric/walls/wall", 2) == 2);  // the run has two walls
  CHECK(run_with("fabric/walls/wall", 1e12) == 2);
  CHECK(run_with("fabric/walls/particle", 1e300) == 2);
  CHECK(run_with("fabric/i", -1) == 2);
  CHECK(run_with("fabric/j", 0.5) == 2);
  SECTION("a dataset claiming 2^40 elements") {
    fs::copy_file(good, bad, fs::copy_options::overwrite_existing);
    REQUIRE(gw::test::write_unwritten_dataset(bad, "fabric/walls/overlap", hsize_t(1) << 40));
    CHECK(gw::test::run_tool(kStiffness + " " + bad + " -o " + (dir / "st.h5").string(), log) == 2);
    INFO(gw::test::slurp(log));
    CHECK(gw::test::slurp(log).find(bad + ": key 'fabric/walls/overlap'") != std::string::npos);
  }
  SECTION("a layer range beyond the run's layers") {
    for (const char* spec : {"layers:99999999999..1", "layers:0..99999999999999999999999", "layers:0..30"}) {
      CHECK(gw::test::run_tool(kStiffness + " " + good + " -o " + (dir / "st.h5").string() + " --volume " + spec, log) == 2);
      INFO(spec << ": " << gw::test::slurp(log));
      CHECK(gw::test::slurp(log).find("key '--volume'") != std::string::npos);
      CHECK(gw::test::slurp(log).find("not in 0..") != std::string::npos);
    }
  }
  CHECK_FALSE(fs::exists(dir / "st.h5"));
  fs::remove_all(dir);
}

TEST_CASE("continuum_wave: a numerical blow-up (4) keeps the probe samples before it, marked incomplete", "[cross_model][faults]") {
  // dt = 4e-3 s is 1.6 x the column's stability limit (2.47e-3 s at degree 2): the highest mode grows
  // from roundoff by about 2.4 x per step and overflows near step 190 of 500. The same run cut at 100
  // steps completes (exit 0); the blown-up run's first 100 samples must equal its samples exactly (the
  // same operations on the same numbers).
  const fs::path dir = scratch("blowup");
  const std::string log = (dir / "log").string(), out = (dir / "c.h5").string(), cut = (dir / "cut.h5").string();
  const std::string cont = kContinuum + " " + GW_SOURCE_DIR + "/tests/verification/continuum/column_isotropic.toml -q"
                           " --set continuum.degree=2 --set continuum.dt=4e-3";
  CHECK(gw::test::run_tool(cont + " --set time.duration=2 -o " + out, log) == 2);  // refused without insisting
  CHECK(gw::test::slurp(log).find("column_isotropic.toml: key 'continuum.dt'") != std::string::npos);  // names the file
  CHECK(gw::test::slurp(log).find("--allow-unstable-dt") != std::string::npos);
  REQUIRE(gw::test::run_tool(cont + " --allow-unstable-dt --set time.duration=0.4 -o " + cut, log) == 0);
  const int code = gw::test::run_tool(cont + " --allow-unstable-dt --set time.duration=2 -o " + out + " --summary " +
                                      (dir / "s.json").string(), log);
  const std::string text = gw::test::slurp(log);
  INFO(text);
  CHECK(code == 4);
  CHECK(text.find("numerical blow-up: non-finite") != std::string::npos);
  CHECK(listing(dir) == "c.h5 cut.h5 log s.json ");
  const gw::h5::File f(out, gw::h5::File::Mode::kRead), r(cut, gw::h5::File::Mode::kRead);
  CHECK(f.get_attr_string("/", "completed") == "false");
  CHECK(f.get_attr_string("/", "stop_reason").find("non-finite") != std::string::npos);
  CHECK(r.get_attr_string("/", "completed") == "true");
  CHECK(r.get_attr_double("/", "steps_done") == 100);
  const std::vector<double> t = f.read_double("probes/time"), t_cut = r.read_double("probes/time");
  INFO(t.size() << " samples kept, steps_done " << f.get_attr_double("/", "steps_done"));
  REQUIRE(t_cut.size() == 100);
  CHECK(t.size() > t_cut.size());  // the blow-up comes after the cut ...
  CHECK(t.size() < 450);           // ... and well before the end (500 steps)
  CHECK(f.get_attr_double("/", "steps_done") == double(t.size() + 1));  // the step whose sample was not finite
  CHECK(std::equal(t_cut.begin(), t_cut.end(), t.begin()));
  for (const char* name : {"probes/walls/sigma_n", "probes/layers/stress", "probes/layers/displacement", "probes/layers/velocity"}) {
    INFO(name);
    const std::vector<double> a = f.read_double(name), b = r.read_double(name);
    REQUIRE(a.size() % t.size() == 0);
    REQUIRE(b.size() == a.size() / t.size() * t_cut.size());
    CHECK(std::all_of(a.begin(), a.end(), [](double x) { return std::isfinite(x); }));
    CHECK(std::equal(b.begin(), b.end(), a.begin()));
  }
  const std::string summary = gw::test::slurp((dir / "s.json").string());
  CHECK(summary.find("\"completed\": false") != std::string::npos);
  CHECK(summary.find("\"n_probe_samples\": " + std::to_string(t.size())) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("continuum_wave: a stiffness file's absurd density, or a run of too many steps, is refused before it starts (2)", "[cross_model][faults]") {
  const fs::path dir = scratch("rho");
  const std::string log = (dir / "log").string(), st = (dir / "st.h5").string(), out = (dir / "c.h5").string();
  // The isotropic test column (c_P = 2 m/s at rho = 1 kg/m^3) with its material from the stiffness file.
  std::ofstream(dir / "column.toml")
      << "[perturbation.pulse]\nshape = \"raised_cosine\"\namplitude = 1.0e-3\nduration = 0.1\n[probes]\n"
         "positions = [0.25, 0.5]\n[time]\nduration = 0.6\n[continuum]\ndegree = 2\n"
         "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.1, 0.1, 1.0]\n";
  const std::string cont = "timeout 60 " + kContinuum + " " + (dir / "column.toml").string() + " -q -o " + out;
  /// A stiffness file of the isotropic column's tensor (lambda = 2 Pa, mu = 1 Pa) with rho_bulk = `rho`.
  auto write_stiffness = [&](double rho) {
    gw::h5::File f(st, gw::h5::File::Mode::kCreate);
    std::vector<double> c(36, 0.0);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) c[6 * i + j] = 2.0;
      c[7 * i] = 4.0;
      c[7 * (i + 3)] = 1.0;
    }
    f.write("stiffness/relaxed/C_voigt", c, {6, 6}, "Pa");
    f.set_attr("stiffness", "rho_bulk", rho);
    f.close();
  };
  // Below 4e-10 kg/m^3 the P wave (sqrt(4 Pa / rho)) would outrun 1e5 m/s: 1e-20 ran for ever, 1e-300 was
  // refused blaming time.duration with NaN figures, -1 without the file's name.
  for (const double rho : {1e-300, 1e-200, 1e-20, 1e-12, 3.9e-10, -1.0, 0.0, std::nan("")}) {
    write_stiffness(rho);
    const auto t0 = std::chrono::steady_clock::now();
    const int code = gw::test::run_tool(cont + " --stiffness " + st, log);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string text = gw::test::slurp(log);
    INFO("rho_bulk = " << rho << " (" << seconds << " s): " << text);
    CHECK(code == 2);
    CHECK(text.find(st + ": key 'stiffness.rho_bulk'") != std::string::npos);
    CHECK(text.find("allowed") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
    CHECK(seconds < 30);  // refused before the run (it takes about 1 s to start MPI and read the files)
  }
  write_stiffness(1e-8);  // c_P = 2e4 m/s, within the bound: 0.6 s of the column in 4e5 steps of 5 DoFs x 3
  CHECK(gw::test::run_tool(cont + " --stiffness " + st, log) == 0);
  fs::remove_all(dir);
}

TEST_CASE("dem_run: a tangential dashpot of 1e300 is a blow-up (4) with the run kept, not a crash after it", "[cross_model][faults]") {
  // Issue 17 defect 1's reproduce command. The Coulomb limit caps the force, the state turns non-finite,
  // the blow-up check stops the run and the file is written; then the summary's lattice speed bound met
  // a fabric whose contacts had all opened (no bond along the axis) and its std::invalid_argument ended
  // dem_run with exit 1. Now the bound is absent for such a fabric and the exit code is the contract's.
  const fs::path dir = scratch("gamma_t");
  const std::string out = (dir / "g.h5").string(), log = (dir / "g.log").string();
  const int code = gw::test::run_tool(kDemRun + " " + kScenes + "seed_fig4_periodic.toml -o " + out +
                                          " --set material.gamma_t=1e300 --set time.duration=4e-5 --set packing.n_x=4 --set packing.n_y=4",
                                      log);
  const std::string text = gw::test::slurp(log);
  INFO(text);
  CHECK(code == 4);
  CHECK(text.find("numerical blow-up") != std::string::npos);
  CHECK(fs::exists(out));
  fs::remove_all(dir);
}
