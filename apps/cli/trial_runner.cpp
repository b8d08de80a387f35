#include "trial_runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "bench/trial_result.h"
#include "core/file.h"

extern char** environ;

namespace si::cli {
namespace {

std::string LastLine(const std::filesystem::path& log) {
  auto text = ReadFile(log, std::size_t{1} << 24);
  if (!text) return "";
  std::string s = *text;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  const auto pos = s.find_last_of("\n\r");
  return pos == std::string::npos ? s : s.substr(pos + 1);
}

std::string Clock(double s) {
  const auto total = static_cast<long>(s + 0.5);
  return total >= 3600 ? fmt::format("{}h{:02d}m", total / 3600, (total / 60) % 60)
                       : fmt::format("{}m{:02d}s", total / 60, total % 60);
}

// Starts one trial; -1 if the process could not be started (errno-like message in `error`).
pid_t Spawn(const bench::Trial& trial, const std::string& caric_dir, const std::filesystem::path& dir,
            std::string& error) {
  std::vector<std::string> args = {"swarm-inspect"};
  for (auto& a : bench::TrialArguments(trial, caric_dir, bench::ResultPath(dir, trial))) args.push_back(a);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string log = bench::LogPath(dir, trial).string();
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = std::string("cannot start the trial: ") + std::strerror(rc);
    return -1;
  }
  return pid;
}

}  // namespace

RunnerCounts RunTrials(const std::vector<bench::Trial>& trials, const std::string& caric_dir,
                       const std::filesystem::path& dir, int jobs, bool progress) {
  RunnerCounts counts;
  std::vector<const bench::Trial*> pending;
  for (const auto& t : trials) {
    if (bench::HasResult(dir, t)) {
      ++counts.skipped;
    } else {
      pending.push_back(&t);
    }
  }
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, const bench::Trial*> running;
  std::size_t next = 0;
  std::size_t done = 0;
  auto report = [&] {
    if (!progress) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string eta = "?";
    if (done > 0) eta = Clock(elapsed / static_cast<double>(done) * static_cast<double>(pending.size() - done));
    std::cerr << fmt::format("{}bench: {}/{} trials done ({} resumed), {} failed, {} running, elapsed {}, ETA {}{}",
                             tty ? "\r" : "", done + counts.skipped, trials.size(), counts.skipped, counts.failed,
                             running.size(), Clock(elapsed), eta, tty ? "   " : "\n");
    std::cerr.flush();
  };
  auto fail = [&](const bench::Trial& t, const std::string& error) {
    ++counts.failed;
    (void)WriteFileAtomic(bench::FailurePath(dir, t), bench::FailureJson(t, error) + "\n");
  };
  report();
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const bench::Trial& t = *pending[next++];
      std::error_code ec;
      std::filesystem::remove(bench::FailurePath(dir, t), ec);  // retried
      std::string error;
      const pid_t pid = Spawn(t, caric_dir, dir, error);
      if (pid < 0) {
        ++done;
        ++counts.ran;
        fail(t, error);
        continue;
      }
      running[pid] = &t;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const bench::Trial& t = *it->second;
    running.erase(it);
    ++done;
    ++counts.ran;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && bench::HasResult(dir, t)) {
      // ok
    } else {
      std::string why = WIFEXITED(status)
                            ? fmt::format("exit code {}", WEXITSTATUS(status))
                            : fmt::format("killed by signal {}", WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      const std::string last = LastLine(bench::LogPath(dir, t));
      if (!last.empty()) why += ": " + last;
      fail(t, why);
    }
    report();
  }
  if (progress && tty) std::cerr << "\n";
  return counts;
}

}  // namespace si::cli
