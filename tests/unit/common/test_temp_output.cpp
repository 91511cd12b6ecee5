// Unit tests of the atomic-output helper: unique temporary names per object and process, removal when
// not committed, rename on commit, and removal when a stopping signal ends the process (checked in a
// forked child, which the signal kills as it would kill a tool).
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/errors.h"
#include "common/temp_output.h"

namespace fs = std::filesystem;

TEST_CASE("TempOutput: a unique name next to the output, removed unless committed", "[temp_output]") {
  const std::string out = "test_temp_output.dat";
  std::remove(out.c_str());
  std::string first;
  {
    gw::TempOutput a(out), b(out);
    first = a.path();
    CHECK(a.path() != b.path());  // two writers onto one output never share a temporary file
    CHECK(a.path().rfind(out + ".tmp.", 0) == 0);
    CHECK(fs::exists(a.path()));
    CHECK(fs::exists(b.path()));
    const mode_t mask = umask(0);
    umask(mask);
    CHECK((fs::status(a.path()).permissions() & fs::perms::all) == fs::perms((0666 & ~mask)));
  }
  CHECK_FALSE(fs::exists(first));
  CHECK_FALSE(fs::exists(out));
  {
    gw::TempOutput a(out);
    std::ofstream(a.path()) << "payload";
    a.commit();
    CHECK_FALSE(fs::exists(a.path()));
  }
  std::ifstream in(out);
  std::string text;
  in >> text;
  CHECK(text == "payload");
  std::remove(out.c_str());
}

TEST_CASE("TempOutput: a directory that cannot take the file is an IoError naming the output", "[temp_output]") {
  CHECK_THROWS_AS(gw::TempOutput("/nonexistent/dir/out.h5"), gw::IoError);
  try {
    gw::TempOutput t("/nonexistent/dir/out.h5");
  } catch (const gw::IoError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/out.h5") != std::string::npos);
  }
}

TEST_CASE("TempOutput: SIGINT and SIGTERM remove the temporary file and end the process by the signal", "[temp_output]") {
  for (int sig : {SIGINT, SIGTERM}) {
    INFO("signal " << sig);
    const std::string name = "test_temp_output_signal.txt";
    std::remove(name.c_str());
    int fds[2];
    REQUIRE(pipe(fds) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      close(fds[0]);
      gw::TempOutput t(name);
      const std::string path = t.path() + "\n";
      if (write(fds[1], path.data(), path.size()) < 0) _exit(10);
      close(fds[1]);
      raise(sig);
      _exit(11);  // not reached: the signal ends the process
    }
    close(fds[1]);
    std::string path;
    char c = 0;
    while (read(fds[0], &c, 1) == 1 && c != '\n') path += c;
    close(fds[0]);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    REQUIRE_FALSE(path.empty());
    CHECK_FALSE(fs::exists(path));
  }
}
