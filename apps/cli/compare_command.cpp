#include "compare_command.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "compare_html.h"
#include "compare_text.h"
#include "core/file.h"
#include "exit_codes.h"
#include "run_comparison.h"
#include "run_folder.h"

namespace si::cli {
namespace {

struct CompareArgs {
  std::string run_a;
  std::string run_b;
  std::string out_dir;
};

int Compare(const CompareArgs& args) {
  auto a = LoadRunFolder(args.run_a);
  if (!a) return Fail("compare: " + a.error().message);
  auto b = LoadRunFolder(args.run_b);
  if (!b) return Fail("compare: " + b.error().message);
  auto comparison = CompareRuns(*a, *b);
  if (!comparison) return Fail("compare: " + comparison.error().message);
  if (!args.out_dir.empty()) {
    const std::filesystem::path out(args.out_dir);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) return Fail("compare: --out " + args.out_dir + ": cannot create the folder: " + ec.message());
    if (auto s = WriteFileAtomic(out / "compare.html", CompareHtml(*comparison)); !s) {
      return Fail("compare: " + s.error().message);
    }
  }
  std::cout << CompareText(*comparison);
  if (!args.out_dir.empty())
    std::cout << "wrote " << (std::filesystem::path(args.out_dir) / "compare.html").string() << "\n";
  return kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, std::function<int()>& action) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand(
      "compare", "two run folders of one scenario side by side: vehicles, points only one detected, scores");
  compare->add_option("RUN_A", args->run_a, "a finished run folder (run --out or ros --out)")->required();
  compare->add_option("RUN_B", args->run_b, "another run folder of the same scenario")->required();
  compare->add_option("--out", args->out_dir, "also write compare.html into this folder (created if needed)");
  compare->callback([&action, args] { action = [args] { return Compare(*args); }; });
}

}  // namespace si::cli
