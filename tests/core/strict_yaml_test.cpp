// The strict YAML mapping every YAML file of this project is read with (core/strict_yaml.h): each key
// consumed once, leftovers are errors naming the file, the line and the dotted key.

#include "core/strict_yaml.h"

#include <gtest/gtest.h>

namespace si {
namespace {

std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYamlTest, ValuesAndFallbacks) {
  StrictYamlMap m(ParseYamlText("a: 2.5\nn: 7\nv: [1, 2, 3]\nname: x\nflag: true\n", "f.yaml"), "f.yaml", "");
  EXPECT_DOUBLE_EQ(m.Number("a", true, 0.0), 2.5);
  EXPECT_EQ(m.Integer("n", 0), 7);
  EXPECT_EQ(m.Vector("v", true, Vec3::Zero()), Vec3(1, 2, 3));
  EXPECT_EQ(m.String("name", true, ""), "x");
  EXPECT_TRUE(m.Bool("flag", false));
  EXPECT_DOUBLE_EQ(m.Number("absent", false, 4.0), 4.0);
  EXPECT_EQ(m.Integer("absent_too", -3), -3);
  m.Finish();  // every key consumed
}

TEST(StrictYamlTest, ErrorsNameFileLineAndKey) {
  const std::string unknown = ErrorOf([] {
    StrictYamlMap m(ParseYamlText("a: 1\ntypo: 2\n", "f.yaml"), "f.yaml", "top");
    m.Number("a", true, 0.0);
    m.Finish();
  });
  EXPECT_NE(unknown.find("f.yaml: line 2"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("top.typo"), std::string::npos) << unknown;
  const std::string missing = ErrorOf([] {
    StrictYamlMap m(ParseYamlText("a: 1\n", "f.yaml"), "f.yaml", "");
    m.Number("b", true, 0.0);
  });
  EXPECT_NE(missing.find("missing required key 'b'"), std::string::npos) << missing;
  const std::string fraction = ErrorOf([] {
    StrictYamlMap m(ParseYamlText("n: 1.5\n", "f.yaml"), "f.yaml", "");
    m.Integer("n", 0);
  });
  EXPECT_NE(fraction.find("expected an integer"), std::string::npos) << fraction;
  const std::string not_bool = ErrorOf([] {
    StrictYamlMap m(ParseYamlText("flag: maybe\n", "f.yaml"), "f.yaml", "");
    m.Bool("flag", false);
  });
  EXPECT_NE(not_bool.find("expected true or false"), std::string::npos) << not_bool;
  EXPECT_NE(ErrorOf([] { StrictYamlMap m(ParseYamlText("- 1\n- 2\n", "f.yaml"), "f.yaml", ""); }), "");
}

}  // namespace
}  // namespace si
