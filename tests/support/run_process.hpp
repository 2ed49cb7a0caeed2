#pragma once
// Runs the gyropanel executable as a user would and captures what it prints.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/test_support.hpp"

namespace gyropanel::test {

struct ProcessResult {
  int exit_status = -1;
  std::string out;
  std::string err;
  std::string all() const { return out + err; }  // for messages that may go to either
};

// args is appended to the executable path as written (the caller quotes what needs it).
inline ProcessResult run_gyropanel(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gyropanel-cli-" + std::to_string(::getpid()) + "-" + std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  const std::string cmd = "'" + exe_path() + "' " + args + " </dev/null >'" + (dir / "out").string() + "' 2>'" +
                          (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  ProcessResult r;
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_bytes(dir / "out");
  r.err = read_bytes(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace gyropanel::test
