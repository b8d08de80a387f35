#include "scenario/load.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace si {
namespace {

TEST(LoadScenarioTest, BuiltinNamesGenerate) {
  auto towers = LoadScenario(kDefaultScenario, std::nullopt);
  ASSERT_TRUE(towers.ok()) << towers.error().message;
  EXPECT_EQ((*towers)->name(), "towers");
}

TEST(LoadScenarioTest, CaricNameWithoutCheckoutAsksForIt) {
  auto mbs = LoadScenario("mbs", std::nullopt);
  ASSERT_FALSE(mbs.ok());
  EXPECT_NE(mbs.error().message.find("--caric DIR"), std::string::npos) << mbs.error().message;
}

TEST(LoadScenarioTest, UnknownNameListsTheBuiltins) {
  auto unknown = LoadScenario("castle", std::nullopt);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("towers, cranes, hangar"), std::string::npos) << unknown.error().message;
}

TEST(LoadScenarioTest, WithCheckoutCaricNamesComeFromItAndTheRestAsWithout) {
  testing::TempDir dir;
  auto towers = LoadScenario("towers", dir.path());  // a built-in beside --caric: generated as usual
  ASSERT_TRUE(towers.ok()) << towers.error().message;
  EXPECT_EQ((*towers)->name(), "towers");
  EXPECT_EQ((*towers)->spec().source, "builtin");
  const auto path = dir.Write("short.yaml", "format_version: 1\ngenerator: {name: towers}\ntime_limit_s: 90\n");
  auto file = LoadScenario(path.string(), dir.path());  // and a file is read
  ASSERT_TRUE(file.ok()) << file.error().message;
  EXPECT_DOUBLE_EQ((*file)->time_limit_s(), 90);
  auto mbs = LoadScenario("mbs", dir.path());
  ASSERT_FALSE(mbs.ok());  // an empty folder: the error names the first missing file
  EXPECT_NE(mbs.error().message.find("mbs"), std::string::npos) << mbs.error().message;
  auto unknown = LoadScenario("castle", dir.path());
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("no such file"), std::string::npos) << unknown.error().message;
}

TEST(LoadScenarioTest, FilesAreReadAsYaml) {
  testing::TempDir dir;
  const auto path = dir.Write("short.yaml", "format_version: 1\ngenerator: {name: towers}\ntime_limit_s: 90\n");
  auto loaded = LoadScenario(path.string(), std::nullopt);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_DOUBLE_EQ((*loaded)->time_limit_s(), 90);
}

}  // namespace
}  // namespace si
