#include "core/io/vector_tracks_json.h"

#include <gtest/gtest.h>

#include "tests/support/rig_builders.h"

namespace marionette::io {
namespace {

using animation::Interpolation;
using animation::VectorKey;
using animation::VectorTrack;

// The text WriteVectorTracks gives for `tracks` on a 3-bone chain, inside an object.
std::string Written(const std::vector<VectorTrack>& tracks) {
  JsonWriter json;
  json.BeginObject();
  WriteVectorTracks("translations", tracks, testing::MakeChain(3, 1.0), &json);
  json.EndObject();
  return json.Finish();
}

TEST(VectorTracksJson, TracksAreWrittenInSkeletonOrderWithTheirTangents) {
  const std::vector<VectorTrack> tracks = {
      {2, {{0.5, Vec3(1, 2, 3), Interpolation::kCubicSpline, Vec3(0, 1, 0), Vec3(0, 0, 1)}}},
      {1, {{0.0, Vec3(0.25, 0, 0), Interpolation::kStep}}},
      {0, {}}};
  EXPECT_EQ(Written(tracks),
            "{\n \"translations\": [\n"
            "  {\"bone\": \"bone_1\", \"keys\": [\n"
            "    {\"t\": 0, \"v\": [0.25, 0, 0], \"interpolation\": \"step\"}]},\n"
            "  {\"bone\": \"bone_2\", \"keys\": [\n"
            "    {\"t\": 0.5, \"v\": [1, 2, 3], \"in\": [0, 1, 0], \"out\": [0, 0, 1], "
            "\"interpolation\": \"cubic-spline\"}]}]}\n");
  EXPECT_EQ(Written({{0, {}}}), "{}\n");  // no track with keys: no member
}

TEST(VectorTracksJson, KeysReadBackExactly) {
  const std::vector<VectorKey> keys = {
      {0.0, Vec3(0.1, -0.2, 1e-17), Interpolation::kCatmullRom},
      {0.5, Vec3(1, 2, 3), Interpolation::kCubicSpline, Vec3(0, 1, 0), Vec3(0, 0, 1)},
      {0.75, Vec3(0, 0, 0), Interpolation::kLinear}};
  const std::string text = Written({{1, keys}});
  const Result<JsonDocument> json = JsonDocument::Parse(text, "walk.keys.json");
  ASSERT_TRUE(json.ok()) << json.error().message;
  const Result<std::vector<JsonValue>> tracks = json->root().Get("translations")->Elements();
  ASSERT_TRUE(tracks.ok());
  const Result<std::vector<VectorKey>> read = ReadVectorKeys(tracks->at(0));
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(*read, keys);
}

TEST(VectorTracksJson, ACubicKeyWithoutTangentsNamesThePlace) {
  const Result<JsonDocument> json = JsonDocument::Parse(
      R"({"keys": [{"t": 0, "v": [0, 0, 0], "interpolation": "cubic-spline"}]})", "a.keys.json");
  ASSERT_TRUE(json.ok());
  const Result<std::vector<VectorKey>> read = ReadVectorKeys(json->root());
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message, "a.keys.json: keys[0].in: missing");
}

}  // namespace
}  // namespace marionette::io
