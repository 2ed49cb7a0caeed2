#pragma once
// Shared helpers for the test programs.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace gyropanel::test {

// Appended rather than concatenated with +: GCC 12 at -O1 warns (-Warray-bounds) inside
// std::string's operator+ inlined here.
inline std::string source_path(const std::string& relative) {
  std::string path = GYROPANEL_SOURCE_DIR;
  path += '/';
  path += relative;
  return path;
}
inline std::string flight_path(const std::string& name) { return source_path("flights/" + name); }
#ifdef GYROPANEL_EXE  // test programs that run build/gyropanel (RUNS_EXE in tests/CMakeLists.txt)
inline std::string exe_path() { return GYROPANEL_EXE; }
#endif

// A whole file's bytes ("" when it cannot be read), and a file written with exactly these bytes.
inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
// The text's lines, without their line breaks.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A crash with no chance to clean up. `work` runs in a child process and calls
// crash_here(byte) at the moment of the crash: the byte goes to the parent and the child
// waits there, everything it made still alive; `while_alive` runs in the parent meanwhile;
// then the child is killed with SIGKILL. Returns the byte, 0 when none came.
using CrashHere = std::function<void(char)>;
inline char run_in_child_then_kill(const std::function<void(const CrashHere&)>& work,
                                   const std::function<void()>& while_alive = {}) {
  int ready[2];
  if (::pipe(ready) != 0) return 0;
  const pid_t pid = ::fork();
  if (pid < 0) return 0;
  if (pid == 0) {
    work([&](char c) {
      [[maybe_unused]] const ssize_t n = ::write(ready[1], &c, 1);
      for (;;) ::pause();
    });
    ::_exit(0);  // never crashed: the parent reads nothing
  }
  ::close(ready[1]);
  char c = 0;
  if (::read(ready[0], &c, 1) != 1) c = 0;
  ::close(ready[0]);
  if (while_alive) while_alive();
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return c;
}

// Width and height from a PNG's IHDR chunk; {0, 0} when it is no PNG.
inline std::pair<int, int> png_size(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  if (!f || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  const auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

}  // namespace gyropanel::test
