#include "core/io/keyframe_recovery.h"

#include <gtest/gtest.h>

namespace marionette::io {
namespace {

Result<std::optional<KeyframeRecovery>> Read(std::string_view text, int bones) {
  Result<JsonDocument> json = JsonDocument::Parse(text, "r.keys.json");
  EXPECT_TRUE(json.ok());
  return ReadKeyframeRecovery(json->root(), bones);
}

TEST(KeyframeRecovery, WrittenAndReadBackExactly) {
  const KeyframeRecovery recovery{"/home/ann/walk \"1\".keys.json",
                                  "walk \"1\"",
                                  1.0 / 3.0,
                                  {Vec3(0.1, -20, 359.5), Vec3(1e-300, 0, -0.0)}};
  JsonWriter json;
  json.BeginObject().Key("format").String("marionette-keys");
  WriteKeyframeRecovery(recovery, &json);
  const std::string text = json.EndObject().Finish();
  EXPECT_NE(text.find("\n \"recovery\": {\"document\": "), std::string::npos) << text;
  Result<std::optional<KeyframeRecovery>> read = Read(text, 2);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_TRUE(read->has_value());
  EXPECT_EQ((*read)->document, recovery.document);
  EXPECT_EQ((*read)->clip, recovery.clip);
  EXPECT_EQ((*read)->playhead, recovery.playhead);
  EXPECT_EQ((*read)->pose, recovery.pose);
}

TEST(KeyframeRecovery, NoMemberNoPoseAndBadMembers) {
  Result<std::optional<KeyframeRecovery>> none = Read(R"({"format": "marionette-keys"})", 2);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  Result<std::optional<KeyframeRecovery>> no_pose =
      Read(R"({"recovery": {"document": "/a.keys.json", "clip": "a", "playhead": 2}})", 2);
  ASSERT_TRUE(no_pose.ok());
  EXPECT_TRUE((*no_pose)->pose.empty());
  const std::pair<const char*, const char*> bad[] = {
      {R"({"recovery": {"playhead": 2}})", "r.keys.json: recovery.document: missing"},
      {R"({"recovery": {"document": "/a", "playhead": 2}})", "r.keys.json: recovery.clip: missing"},
      {R"({"recovery": {"document": 3, "clip": "a", "playhead": 2}})",
       "r.keys.json: recovery.document: not a string (got a number)"},
      {R"({"recovery": {"document": "/a", "clip": "a", "playhead": 2, "pose": [[1, 2, 3]]}})",
       "r.keys.json: recovery.pose: expected an array of 2 elements, got 1"},
      {R"({"recovery": {"document": "/a", "clip": "a", "playhead": 2, "pose": [[1, 2, 3], [1, "x", 3]]}})",
       "r.keys.json: recovery.pose[1][1]: not a number (got a string)"},
  };
  for (const auto& [text, message] : bad) {
    Result<std::optional<KeyframeRecovery>> read = Read(text, 2);
    ASSERT_FALSE(read.ok()) << text;
    EXPECT_EQ(read.error().message, message);
  }
}

}  // namespace
}  // namespace marionette::io
