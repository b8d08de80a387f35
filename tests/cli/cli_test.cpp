// Runs the real swarm-inspect binary: exit codes, one-line errors, JSON output.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "test_util.h"

namespace si {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

CliRun RunCli(const std::string& arguments) {
  const std::string command = std::string(SI_CLI_PATH) + " " + arguments + " 2>&1";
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

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(CliTest, ScenarioListNamesBuiltinsAndCaric) {
  const CliRun run = RunCli("scenario list");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  for (const char* name : {"towers", "cranes", "hangar", "mbs", "crane"}) {
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
  }
}

TEST(CliTest, InfoJsonHasTheDocumentedKeys) {
  const CliRun run = RunCli("scenario info --scenario hangar --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"triangles", "boxes", "interest_points", "vehicles", "time_limit_s", "r_des_mm_per_px"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["r_des_mm_per_px"], 1.0);
  EXPECT_EQ(json["vehicles"].size(), 3u);
  EXPECT_GT(json["triangles"].get<int>(), 0);
}

TEST(CliTest, DefaultScenarioIsTowers) {
  const CliRun run = RunCli("scenario info");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("scenario towers"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("interest points"), std::string::npos);
}

TEST(CliTest, BadInputIsOneLineAndExitCode2) {
  for (const char* args : {"scenario info --scenario castle", "scenario info --scenario mbs",
                           "scenario info --caric /nonexistent/folder --scenario mbs", "scenario info --bogus",
                           "scenario frobnicate", "launch", "scenario export towers"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
  }
}

TEST(CliTest, BadScenarioFileNamesTheFile) {
  testing::TempDir dir;
  const auto path = dir.Write("broken.yaml", "format_version: 1\nname: x\n");
  const CliRun run = RunCli("scenario info --scenario " + path.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.out.find("broken.yaml"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("missing required key 'meshes'"), std::string::npos) << run.out;
}

TEST(CliTest, ExportWritesFilesThatInfoReads) {
  testing::TempDir dir;
  const CliRun exported = RunCli("scenario export hangar --out " + (dir / "out").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.out;
  const CliRun info = RunCli("scenario info --json --scenario " + (dir / "out" / "hangar.yaml").string());
  ASSERT_EQ(info.exit_code, 0) << info.out;
  const CliRun builtin = RunCli("scenario info --json --scenario hangar");
  auto a = nlohmann::json::parse(info.out);
  auto b = nlohmann::json::parse(builtin.out);
  a.erase("source");
  b.erase("source");
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace si
