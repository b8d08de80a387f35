#include "core/file.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace si {
namespace {

TEST(FileTest, AtomicWriteThenRead) {
  testing::TempDir dir;
  const auto path = dir / "result.json";
  ASSERT_TRUE(WriteFileAtomic(path, "{\"a\":1}").ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "result.json.tmp"));
  auto text = ReadFile(path);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, "{\"a\":1}");
}

TEST(FileTest, ErrorsNameThePath) {
  testing::TempDir dir;
  auto missing = ReadFile(dir / "none.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("none.txt: file not found"), std::string::npos);
  auto folder = ReadFile(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("not a regular file"), std::string::npos);
  auto too_big = ReadFile(dir.Write("big.bin", std::string(100, 'x')), 10);
  ASSERT_FALSE(too_big.ok());
  EXPECT_NE(too_big.error().message.find("100 bytes"), std::string::npos);
  auto no_folder = WriteFileAtomic(dir / "missing" / "x.json", "x");
  EXPECT_FALSE(no_folder.ok());
}

}  // namespace
}  // namespace si
