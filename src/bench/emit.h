#pragma once
// Beyond one machine: the trial matrix as a Slurm job array (one trial per array task) or as a GNU
// parallel job list (one command per line). Each runs the same per-trial command as the local runner
// (TrialArguments), writing its own result file under out_dir/trials; `bench collect out_dir` merges.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/suite.h"

namespace si::bench {

// One shell command per trial: the binary, TrialArguments, stdout discarded, stderr to the trial's log.
std::vector<std::string> TrialCommands(const std::vector<Trial>& trials, const std::string& binary,
                                       const std::string& caric_dir, const std::filesystem::path& out_dir);
std::string SlurmScript(const std::vector<Trial>& trials, const std::string& binary, const std::string& caric_dir,
                        const std::filesystem::path& out_dir, const std::string& suite);
std::string ParallelJobs(const std::vector<Trial>& trials, const std::string& binary, const std::string& caric_dir,
                         const std::filesystem::path& out_dir);

}  // namespace si::bench
