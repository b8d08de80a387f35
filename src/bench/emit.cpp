#include "bench/emit.h"

#include <fmt/format.h>

#include "bench/trial_result.h"

namespace si::bench {

std::vector<std::string> TrialCommands(const std::vector<Trial>& trials, const std::string& binary,
                                       const std::string& caric_dir, const std::filesystem::path& out_dir) {
  std::vector<std::string> commands;
  const std::filesystem::path dir = out_dir / "trials";
  for (const auto& t : trials) {
    std::string line = ShellQuote(binary);
    for (const auto& a : TrialArguments(t, caric_dir, ResultPath(dir, t))) {
      line.append(" ");
      line.append(ShellQuote(a));
    }
    line.append(" > /dev/null 2> ");
    line.append(ShellQuote(LogPath(dir, t).string()));
    commands.push_back(line);
  }
  return commands;
}

std::string SlurmScript(const std::vector<Trial>& trials, const std::string& binary, const std::string& caric_dir,
                        const std::filesystem::path& out_dir, const std::string& suite) {
  std::string s = fmt::format(
      "#!/bin/bash\n"
      "# swarm-inspect bench --suite {0}: {1} trials, one per array task. Submit with\n"
      "#   sbatch {2}\n"
      "# then merge with: swarm-inspect bench collect {3}\n"
      "#SBATCH --job-name=si-bench-{0}\n"
      "#SBATCH --array=0-{4}\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output={3}/trials/slurm-%a.out\n"
      "set -u\n"
      "mkdir -p {3}/trials\n"
      "case \"$SLURM_ARRAY_TASK_ID\" in\n",
      suite, trials.size(), ShellQuote((out_dir / "bench.slurm").string()), ShellQuote(out_dir.string()),
      trials.empty() ? 0 : trials.size() - 1);
  const auto commands = TrialCommands(trials, binary, caric_dir, out_dir);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    s += fmt::format("  {})\n    # {}\n    [ -f {} ] && exit 0  # finished before\n    exec {} ;;\n", i, trials[i].id,
                     ShellQuote(ResultPath(out_dir / "trials", trials[i]).string()), commands[i]);
  }
  s += "  *) echo \"no trial $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return s;
}

std::string ParallelJobs(const std::vector<Trial>& trials, const std::string& binary, const std::string& caric_dir,
                         const std::filesystem::path& out_dir) {
  std::string s;
  const auto commands = TrialCommands(trials, binary, caric_dir, out_dir);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    s += fmt::format("[ -f {} ] || {}\n", ShellQuote(ResultPath(out_dir / "trials", trials[i]).string()), commands[i]);
  }
  return s;
}

}  // namespace si::bench
