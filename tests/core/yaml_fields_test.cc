#include "core/yaml_fields.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace foresight {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(YamlFieldsTest, ReadsTypedValuesAndDefaults) {
  const std::string path = WriteTemp("ok.yaml", "a: 3\nb: hello\nc: [1, 2]\n");
  YamlFields f(LoadYamlFile(path), path);
  EXPECT_EQ(f.Get<int>("a"), 3);
  EXPECT_EQ(f.Get<std::string>("b"), "hello");
  EXPECT_EQ(f.Get<std::vector<int>>("c").size(), 2u);
  EXPECT_EQ(f.Get<double>("missing", 1.5), 1.5);
}

TEST(YamlFieldsTest, BadValueNamesFileLineFieldAndValue) {
  const std::string path = WriteTemp("bad.yaml", "a: 3\nsteps: lots\n");
  YamlFields f(LoadYamlFile(path), path);
  try {
    f.Get<int>("steps");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("steps"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lots"), std::string::npos) << msg;
  }
}

TEST(YamlFieldsTest, MissingRequiredFieldAndUnknownField) {
  const std::string path = WriteTemp("m.yaml", "x:\n  y: 1\n  zz: 2\n");
  YamlFields f(LoadYamlFile(path), path);
  EXPECT_THROW(f.Get<int>("nope"), Error);
  YamlFields x = f.Child("x");
  try {
    x.RejectUnknown({"y"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.zz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(":3"), std::string::npos) << e.what();
  }
}

TEST(YamlFieldsTest, MissingAndMalformedFiles) {
  EXPECT_THROW(LoadYamlFile("/nonexistent/file.yaml"), Error);
  const std::string path = WriteTemp("syntax.yaml", "a: [1, 2\nb: 3\n");
  try {
    LoadYamlFile(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
}  // namespace foresight
