// Running the foldkit binary as a user would, for the tests that check commands end to end:
// exit code, stdout, stderr; scratch files in a folder of this process's own.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace foldkit::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

// A folder of this process's own: test processes run in parallel (and other builds' suites may
// run at the same time on the same machine), and fixed names in the shared temp dir collide.
inline std::string cli_tmp(const std::string& name) {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "/foldkit-cli-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir + "/" + name;
}

// `FOLDKIT_BINARY args`, its stdout collected and its stderr read back from a file.
inline CliRun run_cli(const std::string& args) {
  const std::string err_path = cli_tmp("stderr.txt");
  const std::string cmd = std::string(FOLDKIT_BINARY) + " " + args + " 2>" + err_path;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

}  // namespace foldkit::test
