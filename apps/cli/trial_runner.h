#pragma once
// Runs trials as separate processes of this same binary (`/proc/self/exe run --json ...`), N at a
// time, skipping trials whose result exists, recording failures instead of aborting, with a progress
// line on stderr. SIGINT or SIGTERM stops every running trial (TERM, then KILL) before it returns.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/suite.h"

namespace si::cli {

struct RunnerCounts {
  std::size_t ran = 0;
  std::size_t skipped = 0;  // finished before (resume)
  std::size_t failed = 0;
  // Set when SIGINT or SIGTERM stopped the run: the signal, the trials it stopped mid-run (killed, no
  // result, run again on resume) and those never started.
  int signal = 0;
  std::size_t stopped = 0;
  std::size_t not_started = 0;
};

RunnerCounts RunTrials(const std::vector<bench::Trial>& trials, const std::string& caric_dir,
                       const std::filesystem::path& trials_dir, int jobs, bool progress);

}  // namespace si::cli
