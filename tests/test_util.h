#pragma once
// Helpers shared by the tests: a temporary folder per test and small file writers.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include <unistd.h>

namespace si::testing {

// The public CARIC files the tests that fly real sites read: $CARIC_DIR if set (as it is: a wrong path
// fails those tests with the loader's error, never skips them), else the caric_mission folder beside
// this repository (../shared/caric_mission, given to the test target as SI_CARIC_MISSION_DIR); none
// when that holds no worlds/ folder (those tests then skip).
inline std::optional<std::filesystem::path> CaricMissionDir() {
  if (const char* env = std::getenv("CARIC_DIR"); env != nullptr && *env != '\0') return std::filesystem::path(env);
  std::filesystem::path dir;
#ifdef SI_CARIC_MISSION_DIR
  dir = SI_CARIC_MISSION_DIR;
#endif
  std::error_code ec;
  if (dir.empty() || !std::filesystem::is_directory(dir / "worlds", ec)) return std::nullopt;
  return dir;
}

// A fresh folder under the system temp dir, removed when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "si_test";
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    path_ = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  // Writes `bytes` to path()/name (creating sub-folders) and returns the full path.
  std::filesystem::path Write(const std::string& name, std::string_view bytes) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace si::testing
