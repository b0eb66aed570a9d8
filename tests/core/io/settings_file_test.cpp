#include "core/io/settings_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

TEST(SettingsFile, DefaultsWithoutAFileAndTheIntervalFromOne) {
  const std::string dir = testing::MakeTempDir("settings");
  Result<Settings> none = ReadSettings(dir + "/settings.json");
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->autosave_interval_seconds, 30.0);
  std::ofstream(dir + "/settings.json") << R"({"autosave_interval_seconds": 2.5, "other": 1})";
  Result<Settings> read = ReadSettings(dir + "/settings.json");
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->autosave_interval_seconds, 2.5);
  std::ofstream(dir + "/settings.json") << "{}";
  EXPECT_EQ(ReadSettings(dir + "/settings.json")->autosave_interval_seconds, 30.0);
}

TEST(SettingsFile, AMalformedFileIsAnErrorNamingThePlace) {
  const std::string dir = testing::MakeTempDir("settings");
  const std::pair<const char*, const char*> bad[] = {
      {R"({"autosave_interval_seconds": "often"})",
       "settings.json: autosave_interval_seconds: not a number (got a string)"},
      {R"({"autosave_interval_seconds": -1})",
       "settings.json: autosave_interval_seconds: negative (0 turns autosave off)"},
      {"[30]", "settings.json: not an object (got an array)"},
  };
  for (const auto& [text, message] : bad) {
    std::ofstream(dir + "/settings.json") << text;
    Result<Settings> read = ReadSettings(dir + "/settings.json");
    ASSERT_FALSE(read.ok()) << text;
    EXPECT_EQ(read.error().message, message);
  }
  std::ofstream(dir + "/settings.json") << "{\"autosave_interval_seconds\": ";
  Result<Settings> truncated = ReadSettings(dir + "/settings.json");
  ASSERT_FALSE(truncated.ok());
  EXPECT_TRUE(truncated.error().message.starts_with("settings.json: "))
      << truncated.error().message;
}

}  // namespace
}  // namespace marionette::io
