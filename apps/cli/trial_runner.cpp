#include "trial_runner.h"

#include "progress_line.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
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

// SIGINT and SIGTERM (a scheduler, `kill PID`, Ctrl-C) and SIGCHLD (a trial ended) are blocked while
// trials run and taken one at a time with sigtimedwait: no handler, no race between a check and a wait.
sigset_t RunnerSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCHLD);
  return set;
}

// Waits up to `timeout_s` for one of RunnerSignals(); the signal number, or 0 on timeout.
int WaitSignal(const sigset_t& set, double timeout_s) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(timeout_s);
  ts.tv_nsec = static_cast<long>((timeout_s - static_cast<double>(ts.tv_sec)) * 1e9);
  while (true) {
    const int sig = sigtimedwait(&set, nullptr, &ts);
    if (sig >= 0) return sig;
    if (errno != EINTR) return 0;  // EAGAIN: timed out
  }
}

// Starts one trial; -1 if the process could not be started (errno-like message in `error`). The trial
// starts with an empty signal mask and default SIGINT/SIGTERM, whatever the runner blocks.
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
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t defaults = RunnerSignals();
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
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
  const sigset_t signals = RunnerSignals();
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &signals, &old_mask);

  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, const bench::Trial*> running;
  std::size_t next = 0;
  std::size_t done = 0;
  ProgressLine line(progress);
  auto report = [&] {
    if (!progress) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string eta = "?";
    if (done > 0) eta = Clock(elapsed / static_cast<double>(done) * static_cast<double>(pending.size() - done));
    line.Update(fmt::format("bench: {}/{} trials done ({} resumed), {} failed, {} running, elapsed {}, ETA {}",
                            done + counts.skipped, trials.size(), counts.skipped, counts.failed, running.size(),
                            Clock(elapsed), eta));
  };
  auto fail = [&](const bench::Trial& t, const std::string& error) {
    ++counts.failed;
    (void)WriteFileAtomic(bench::FailurePath(dir, t), bench::FailureJson(t, error) + "\n");
  };
  // Reaps every trial that has ended; a trial stopped by the runner itself is neither done nor failed
  // (its result is absent, so a rerun runs it again).
  auto reap = [&](bool stopping) {
    int status = 0;
    pid_t pid = 0;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const bench::Trial& t = *it->second;
      running.erase(it);
      // A trial stopped after it wrote its result (atomically) has finished.
      const bool ok = bench::HasResult(dir, t) && ((WIFEXITED(status) && WEXITSTATUS(status) == 0) || stopping);
      if (stopping && !ok) {
        ++counts.stopped;
        continue;
      }
      ++done;
      ++counts.ran;
      if (!ok) {
        std::string why = WIFEXITED(status)
                              ? fmt::format("exit code {}", WEXITSTATUS(status))
                              : fmt::format("killed by signal {}", WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        const std::string last = LastLine(bench::LogPath(dir, t));
        if (!last.empty()) why += ": " + last;
        fail(t, why);
      }
      if (!stopping) report();
    }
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
    const int sig = WaitSignal(signals, 1.0);
    if (sig == SIGINT || sig == SIGTERM) {
      counts.signal = sig;
      break;
    }
    reap(false);  // SIGCHLD, or a timeout (a SIGCHLD merged with another is still reaped)
  }
  if (counts.signal != 0) {
    // Stop every running trial: TERM, then KILL after kStopGrace_s; none outlives the runner.
    constexpr double kStopGrace_s = 10.0;
    for (const auto& [pid, trial] : running) kill(pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kStopGrace_s);
    while (!running.empty()) {
      reap(true);
      if (running.empty()) break;
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0.0) {
        for (const auto& [pid, trial] : running) kill(pid, SIGKILL);
        for (const auto& [pid, trial] : running) waitpid(pid, nullptr, 0);
        counts.stopped += running.size();
        running.clear();
        break;
      }
      (void)WaitSignal(signals, std::min(left, 0.2));
    }
    counts.not_started = pending.size() - next;
  }
  line.Done();
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return counts;
}

}  // namespace si::cli
