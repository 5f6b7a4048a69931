// Runs a shell command for the command tests and keeps its status and combined output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace bfsph::testing {

struct CommandRun {
  int status = -1;     // exit status; 128 + n for a process killed by signal n (as a shell reports)
  std::string output;  // stdout and stderr
};

inline CommandRun run_command(const std::string& command) {
  CommandRun r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// 'path' for a shell command line.
inline std::string quoted(const std::filesystem::path& p) {
  std::string q = p.string();  // built in place: GCC 12 warns (-Wrestrict) on "'" + std::string
  q.insert(q.begin(), '\'');
  q.push_back('\'');
  return q;
}

}  // namespace bfsph::testing
