#include "bench_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "bench/emit.h"
#include "bench/report.h"
#include "bench/safety.h"
#include "bench/suite.h"
#include "bench/trial_result.h"
#include "core/file.h"
#include "exit_codes.h"
#include "trial_runner.h"

namespace si::cli {
namespace {

struct BenchArgs {
  std::string suite;
  int jobs = 0;
  std::string out_dir;
  int seeds = 0;
  std::string caric_dir;
  std::string emit;
  std::string collect_dir;
  bool quiet = false;
};

std::string SelfPath() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("swarm-inspect") : p.string();
}

std::vector<bench::TrialOutcome> Outcomes(const std::vector<bench::Trial>& trials, const std::filesystem::path& dir) {
  std::vector<bench::TrialOutcome> outcomes;
  for (const auto& t : trials) outcomes.push_back(bench::ReadOutcome(dir / "trials", t));
  return outcomes;
}

int Report(const std::vector<bench::Trial>& trials, const std::filesystem::path& out) {
  const auto outcomes = Outcomes(trials, out);
  if (auto s = bench::WriteReport(outcomes, out); !s) return Fail(s.error().message);
  std::size_t ok = 0;
  std::size_t failed = 0;
  for (const auto& o : outcomes) {
    ok += o.status == bench::TrialStatus::kOk;
    failed += o.status == bench::TrialStatus::kFailed;
  }
  std::cout << bench::ComparisonMarkdown(bench::Curves(outcomes)) << "\n";
  const auto safety = bench::SafetyRows(outcomes);
  std::cout << bench::SafetyMarkdown(safety) << "\n";
  std::cout << fmt::format(
      "safety: {}\n",
      bench::SafetyBarMet(safety)
          ? "MET (no collision, every vehicle away from its spawn, every survivor home or holding still)"
          : "NOT MET (collisions, moving survivors, vehicles that never left their spawn or failed trials above)");
  std::cout << fmt::format(
      "{} trials: {} ok, {} failed, {} missing; wrote {}/trials.jsonl, summary.csv, "
      "comparison.md, safety.md, structures.md and the SVG plots\n",
      outcomes.size(), ok, failed, outcomes.size() - ok - failed, out.string());
  for (const auto& o : outcomes) {
    if (o.status == bench::TrialStatus::kFailed) std::cout << "  failed: " << o.trial.id << ": " << o.error << "\n";
  }
  return kExitOk;
}

int Run(const BenchArgs& args) {
  auto suite = bench::LoadSuite(args.suite);
  if (!suite) return Fail("--suite: " + suite.error().message);
  if (!args.caric_dir.empty()) {
    suite = bench::WithCaricScenarios(*suite);
  } else if (const auto caric = bench::CaricScenariosOf(*suite); !caric.empty()) {
    return Fail("--suite " + args.suite + ": scenario '" + caric.front() +
                "' is a CARIC site: give the caric_mission checkout with --caric DIR");
  }
  const std::vector<bench::Trial> trials = bench::ExpandTrials(*suite, args.seeds);
  const std::filesystem::path out(args.out_dir.empty() ? "out/bench-" + suite->name : args.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out / "trials", ec);
  if (ec) return Fail("--out " + out.string() + ": cannot create the folder: " + ec.message());
  const std::filesystem::path abs_out = std::filesystem::absolute(out, ec);
  if (auto s = WriteFileAtomic(out / "matrix.json", bench::MatrixJson(suite->name, trials)); !s) {
    return Fail(s.error().message);
  }
  std::string caric;
  if (!args.caric_dir.empty()) caric = std::filesystem::absolute(args.caric_dir, ec).string();
  if (args.emit == "slurm") {
    const auto path = out / "bench.slurm";
    if (auto s = WriteFileAtomic(path, bench::SlurmScript(trials, SelfPath(), caric, abs_out, suite->name)); !s) {
      return Fail(s.error().message);
    }
    std::cout << fmt::format("wrote {} ({} array tasks); after `sbatch {}`: swarm-inspect bench collect {}\n",
                             path.string(), trials.size(), path.string(), out.string());
    return kExitOk;
  }
  if (args.emit == "parallel") {
    const auto path = out / "jobs.txt";
    if (auto s = WriteFileAtomic(path, bench::ParallelJobs(trials, SelfPath(), caric, abs_out)); !s) {
      return Fail(s.error().message);
    }
    std::cout << fmt::format("wrote {} ({} jobs); run `parallel -j N < {}`, then swarm-inspect bench collect {}\n",
                             path.string(), trials.size(), path.string(), out.string());
    return kExitOk;
  }
  const int jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const RunnerCounts counts = RunTrials(trials, caric, out / "trials", jobs, !args.quiet);
  if (counts.signal != 0) {
    std::cerr << fmt::format(
        "swarm-inspect: bench stopped by {}: {} trials finished, {} stopped mid-run, {} not started; "
        "the same command resumes\n",
        counts.signal == SIGINT ? "SIGINT" : "SIGTERM", counts.ran + counts.skipped, counts.stopped,
        counts.not_started);
    return 128 + counts.signal;  // the shell's convention for "ended by signal N"
  }
  if (counts.skipped > 0) std::cout << counts.skipped << " trials had results already (resumed)\n";
  return Report(trials, out);
}

int Collect(const BenchArgs& args) {
  const std::filesystem::path out(args.collect_dir);
  auto text = ReadFile(out / "matrix.json", std::size_t{1} << 26);
  if (!text) return Fail("bench collect " + out.string() + ": no matrix.json (not a bench folder?)");
  auto trials = bench::ParseMatrixJson(*text, (out / "matrix.json").string());
  if (!trials) return Fail(trials.error().message);
  return Report(*trials, out);
}

}  // namespace

void AddBenchCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* bench = app.add_subcommand("bench", "run a matrix of trials (scenario x fleet x strategy x seed)");
  bench->require_subcommand(0, 1);
  bench->add_option("--suite", args->suite,
                    "built-in suite (paper, quick, safety, structures, caric) or a suite YAML file");
  bench->add_option("--jobs", args->jobs, "trials at a time (default: the number of cores)")->check(CLI::Range(1, 256));
  bench->add_option("--out", args->out_dir, "output folder (default out/bench-SUITE)");
  bench->add_option("--seeds", args->seeds, "seeds per configuration (default: the suite's)")
      ->check(CLI::Range(1, 1000));
  bench->add_option("--caric", args->caric_dir, "run on a caric_mission checkout's scenarios")
      ->check(CLI::ExistingDirectory);
  bench->add_option("--emit", args->emit, "write a job script instead of running: slurm or parallel")
      ->check(CLI::IsMember({"slurm", "parallel"}));
  bench->add_flag("--quiet", args->quiet, "no progress line");
  CLI::App* collect = bench->add_subcommand("collect", "merge the trial files of DIR into the summary and plots");
  collect->add_option("DIR", args->collect_dir, "a bench output folder")->required()->check(CLI::ExistingDirectory);
  collect->callback([&action, args] { action = [args] { return Collect(*args); }; });
  bench->callback([&action, args, collect] {
    if (collect->parsed()) return;
    if (args->suite.empty()) throw CLI::RequiredError("--suite");
    action = [args] { return Run(*args); };
  });
}

}  // namespace si::cli
