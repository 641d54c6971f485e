#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "io/config_reader.hpp"

using namespace activesurf;

namespace {
std::string write_temp(const std::string& text) {
  // ctest runs each test case in its own process, possibly in parallel: make names unique.
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string path = ::testing::TempDir() + "activesurf_cfg_" + info->name() + "_" + std::to_string(counter++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::string& text, void (*read)(ConfigSection&)) {
  try {
    ConfigSection c = load_config(write_temp(text));
    read(c);
    c.finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
void read_basic(ConfigSection& c) {
  c.require_positive("radius");
  c.get<int>("level", 3);
  auto s = c.section("solver");
  s.require<double>("tolerance");
  s.finish();
}
}  // namespace

TEST(ConfigReader, ReadsValuesDefaultsAndSections) {
  ConfigSection c = load_config(write_temp("radius: 2.5\nsolver:\n  tolerance: 1e-6\n"));
  EXPECT_DOUBLE_EQ(c.require_positive("radius"), 2.5);
  EXPECT_EQ(c.get<int>("level", 3), 3);
  auto s = c.section("solver");
  EXPECT_DOUBLE_EQ(s.require<double>("tolerance"), 1e-6);
  EXPECT_NO_THROW(s.finish());
  EXPECT_NO_THROW(c.finish());
}

TEST(ConfigReader, UnknownKeyIsNamedWithASuggestion) {
  const auto msg = error_of("radius: 1\nlevle: 2\nsolver: {tolerance: 1}\n", read_basic);
  EXPECT_NE(msg.find("levle: unknown key (did you mean 'level'?)"), std::string::npos) << msg;
  const auto nested = error_of("radius: 1\nsolver: {tolerance: 1, tolerence: 2}\n", read_basic);
  EXPECT_NE(nested.find("solver.tolerence: unknown key"), std::string::npos) << nested;
}

TEST(ConfigReader, WrongTypeMissingValueAndNonPhysicalValueAreNamed) {
  EXPECT_NE(error_of("radius: big\nsolver: {tolerance: 1}\n", read_basic).find("radius: expected a number, got 'big'"),
            std::string::npos);
  EXPECT_NE(error_of("radius: 1\nlevel: 2.5\nsolver: {tolerance: 1}\n", read_basic).find("level: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of("radius: 1\n", read_basic).find("solver: required section is missing"), std::string::npos);
  EXPECT_NE(error_of("solver: {tolerance: 1}\n", read_basic).find("radius: required value is missing"),
            std::string::npos);
  EXPECT_NE(error_of("radius: -1\nsolver: {tolerance: 1}\n", read_basic).find("radius: must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("radius: 1\nsolver: [1, 2]\n", read_basic).find("solver: expected a mapping"),
            std::string::npos);
}

TEST(ConfigReader, MalformedYamlAndMissingFileNameTheFile) {
  const std::string path = write_temp("radius: [1, 2\n");
  try {
    load_config(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": malformed YAML at line"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_config("/nonexistent/file.yaml"), ConfigError);
}

TEST(ConfigReader, ClosestMatchIgnoresFarAwayWords) {
  EXPECT_EQ(closest_match("tolerence", {"tolerance", "radius"}), "tolerance");
  EXPECT_EQ(closest_match("zzz", {"tolerance", "radius"}), "");
}
