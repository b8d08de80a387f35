#pragma once
// Runs the real swarm-inspect binary (SI_CLI_PATH) through the shell and captures its output.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace si::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// `prefix` goes before the binary, e.g. "VAR=value " for the environment.
inline CliRun RunCli(const std::string& arguments, const std::string& prefix = "") {
  const std::string command = prefix + std::string(SI_CLI_PATH) + " " + arguments + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

}  // namespace si::testing
