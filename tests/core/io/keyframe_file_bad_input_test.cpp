// Corrupt keyframe files: each is refused with one line naming the file and the JSON path.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/keyframe_file.h"
#include "tests/support/rig_builders.h"

namespace marionette::io {
namespace {

using animation::Interpolation;
using animation::Key;
using animation::Track;
using Json = nlohmann::json;

// hip -> thigh -> shin along +x.
rig::Skeleton MakeLeg() {
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3(0, 0, 0), 1),
                                  testing::MakeBone(0, Vec3(1, 0, 0), 1),
                                  testing::MakeBone(1, Vec3(2, 0, 0), 1)};
  bones[0].name = "hip";
  bones[1].name = "thigh";
  bones[2].name = "shin";
  return rig::Skeleton::Create(std::move(bones), "leg").value();
}

// tracks[0]: thigh, keys at 0, 0.5, 1 s; tracks[1]: shin, keys at 0.25 (Bézier, with handles on
// θ2), 2 s;
// ik_handles: [shin (pinned), thigh].
Json BaseFile() {
  KeyframeDocument document;
  document.rig_path = "leg.json";
  document.clip.tracks = {Track{1,
                                {Key{0, Vec3(0, 10, 0), Interpolation::kCatmullRom},
                                 Key{0.5, Vec3(0, 20, 0), Interpolation::kLinear},
                                 Key{1, Vec3(0, 0, 0), Interpolation::kStep}}},
                          Track{2,
                                {Key{0.25, Vec3(5, 0, 0), Interpolation::kBezier},
                                 Key{2, Vec3(0, 0, -360), Interpolation::kCatmullRom}}}};
  // shin's first key: θ2's in-side free and out-side aligned.
  animation::ChannelHandles& handles = document.clip.tracks[1].keys[0].handles[1];
  handles = {animation::HandleType::kFree, animation::HandleType::kAligned, {-0.1, 2}, {0.5, -10}};
  document.handles = {{2, true}, {1, false}};
  return Json::parse(WriteKeyframeText(document, MakeLeg()));
}

struct BadKeys {
  BadKeys(std::string test_name, std::function<void(Json&)> mutation,
          std::map<std::string, std::string> text_edits, std::string expected_text,
          std::string whole_text = "")
      : name(std::move(test_name)),
        mutate(std::move(mutation)),
        edits(std::move(text_edits)),
        expected(std::move(expected_text)),
        text(std::move(whole_text)) {}

  std::string name;                          // test name suffix
  std::function<void(Json&)> mutate;         // applied to BaseFile()
  std::map<std::string, std::string> edits;  // text replacements in the dumped JSON
  std::string expected;                      // substring of the message, after the file name
  std::string text;                          // when not empty: the whole file instead
};

// gtest prints a parameter by its name, not its bytes.
void PrintTo(const BadKeys& bad, std::ostream* out) { *out << bad.name; }

std::vector<BadKeys> BadFiles() {
  const auto none = [](Json&) {};
  return {
      {"syntax",
       none,
       {},
       "line 2, column 28 (in tracks[0]): syntax error",
       "{\"format\": \"marionette-keys\",\n \"tracks\": [{\"bone\": \"hip\",}]}"},
      {"nan_literal", none, {{"\"t\":0.5", "\"t\":NaN"}}, "(in tracks[0].keys[1]): syntax error"},
      {"number_overflow",
       none,
       {{"\"t\":0.5", "\"t\":1e999"}},
       "(in tracks[0].keys[1]): number overflow parsing '1e999'"},
      {"top_level_array",
       none,
       {},
       "expected an object with \"format\": \"marionette-keys\" (got "
       "an array)",
       "[]"},
      {"format_missing", [](Json& j) { j.erase("format"); }, {}, "format: missing"},
      {"wrong_format",
       [](Json& j) { j["format"] = "marionette-eval"; },
       {},
       "format: \"marionette-eval\" is not a keyframe file (expected \"marionette-keys\")"},
      {"version_5",
       [](Json& j) { j["version"] = 5; },
       {},
       "version: version 5 is not supported (supported: versions 1 to 4)"},
      {"version_0",
       [](Json& j) { j["version"] = 0; },
       {},
       "version: version 0 is not supported (supported: versions 1 to 4)"},
      {"version_string",
       [](Json& j) { j["version"] = "1"; },
       {},
       "version: not an integer (got a string)"},
      {"rig_missing", [](Json& j) { j.erase("rig"); }, {}, "rig: missing"},
      {"rig_path_empty", [](Json& j) { j["rig"]["path"] = ""; }, {}, "rig.path: empty path"},
      {"fingerprint_short",
       [](Json& j) { j["rig"]["fingerprint"] = "abc"; },
       {},
       "rig.fingerprint: \"abc\" is not 16 lowercase hex digits"},
      {"fps_zero", [](Json& j) { j["fps"] = 0; }, {}, "fps: must be > 0 (got 0)"},
      {"fps_negative", [](Json& j) { j["fps"] = -24; }, {}, "fps: must be > 0 (got -24)"},
      {"fps_string", [](Json& j) { j["fps"] = "x"; }, {}, "fps: not a number (got a string)"},
      {"range_start_after_end",
       [](Json& j) {
         j["range"] = {{"start_frame", 10}, {"end_frame", 5}};
       },
       {},
       "range: start_frame 10 is after end_frame 5"},
      {"range_fractional",
       [](Json& j) { j["range"]["end_frame"] = 4.5; },
       {},
       "range.end_frame: not an integer (got 4.5)"},
      {"range_missing_end",
       [](Json& j) { j["range"].erase("end_frame"); },
       {},
       "range.end_frame: missing"},
      {"tracks_missing", [](Json& j) { j.erase("tracks"); }, {}, "tracks: missing"},
      {"tracks_not_array",
       [](Json& j) { j["tracks"] = Json::object(); },
       {},
       "tracks: not an array (got an object)"},
      {"bone_missing",
       [](Json& j) { j["tracks"][1].erase("bone"); },
       {},
       "tracks[1].bone: missing"},
      {"bone_not_string",
       [](Json& j) { j["tracks"][0]["bone"] = 1; },
       {},
       "tracks[0].bone: not a string (got a number)"},
      {"unknown_bone_with_matching_fingerprint",
       [](Json& j) { j["tracks"][1]["bone"] = "hand.L"; },
       {},
       "tracks[1].bone: \"hand.L\" is not in the rig, yet the rig's fingerprint matches the "
       "file's"},
      {"bone_twice",
       [](Json& j) { j["tracks"][1]["bone"] = "thigh"; },
       {},
       "tracks[1].bone: \"thigh\" is listed twice (also at tracks[0].bone)"},
      {"keys_missing",
       [](Json& j) { j["tracks"][0].erase("keys"); },
       {},
       "tracks[0].keys: missing"},
      {"keys_not_array",
       [](Json& j) { j["tracks"][0]["keys"] = 3; },
       {},
       "tracks[0].keys: not an array (got a number)"},
      {"key_not_object",
       [](Json& j) { j["tracks"][0]["keys"][2] = 1; },
       {},
       "tracks[0].keys[2]: not an object (got a number)"},
      {"t_missing",
       [](Json& j) { j["tracks"][1]["keys"][0].erase("t"); },
       {},
       "tracks[1].keys[0].t: missing"},
      {"t_negative",
       [](Json& j) { j["tracks"][1]["keys"][0]["t"] = -0.5; },
       {},
       "tracks[1].keys[0].t: negative time -0.5 (key times are seconds ≥ 0)"},
      {"t_string",
       [](Json& j) { j["tracks"][0]["keys"][1]["t"] = "0.5"; },
       {},
       "tracks[0].keys[1].t: not a number (got a string)"},
      {"t_null",
       [](Json& j) { j["tracks"][0]["keys"][1]["t"] = nullptr; },
       {},
       "tracks[0].keys[1].t: not a number (got null)"},
      {"duplicate_key_times",
       [](Json& j) { j["tracks"][0]["keys"][2]["t"] = 0.5; },
       {},
       "tracks[0].keys[2].t: duplicate key time 0.5 (keys[1] has the same time)"},
      {"times_decreasing",
       [](Json& j) { j["tracks"][1]["keys"][1]["t"] = 0.125; },
       {},
       "tracks[1].keys[1].t: key times must be strictly increasing (0.125 after 0.25 at "
       "keys[0])"},
      {"xzx_of_two",
       [](Json& j) {
         j["tracks"][0]["keys"][0]["xzx"] = {1, 2};
       },
       {},
       "tracks[0].keys[0].xzx: expected an array of 3 elements, got 2"},
      {"xzx_with_null",
       [](Json& j) { j["tracks"][1]["keys"][1]["xzx"][2] = nullptr; },
       {},
       "tracks[1].keys[1].xzx[2]: not a number (got null)"},
      {"xzx_not_array",
       [](Json& j) { j["tracks"][1]["keys"][1]["xzx"] = 0; },
       {},
       "tracks[1].keys[1].xzx: not an array (got a number)"},
      {"unknown_interpolation",
       [](Json& j) { j["tracks"][0]["keys"][1]["interpolation"] = "cubic"; },
       {},
       "tracks[0].keys[1].interpolation: unknown interpolation \"cubic\" (expected "
       "\"catmull-rom\", \"linear\", \"step\" or \"bezier\")"},
      {"bezier_before_version_3",
       [](Json& j) {
         j["version"] = 2;
         j["tracks"][1]["keys"][0].erase("handles");
       },
       {},
       "tracks[1].keys[0].interpolation: unknown interpolation \"bezier\" (expected "
       "\"catmull-rom\", \"linear\" or \"step\")"},
      {"handles_not_array",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"] = 1; },
       {},
       "tracks[1].keys[0].handles: not an array (got a number)"},
      {"handles_of_two",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"].erase(2); },
       {},
       "tracks[1].keys[0].handles: expected an array of 3 elements, got 2"},
      {"handle_channel_not_object",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][2] = "auto"; },
       {},
       "tracks[1].keys[0].handles[2]: not an object (got a string)"},
      {"handle_type_missing",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][0].erase("type"); },
       {},
       "tracks[1].keys[0].handles[0].type: missing"},
      {"handle_type_of_one",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][0]["type"] = {"auto"}; },
       {},
       "tracks[1].keys[0].handles[0].type: expected an array of 2 elements, got 1"},
      {"handle_type_unknown",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][1]["type"][1] = "smooth"; },
       {},
       "tracks[1].keys[0].handles[1].type[1]: unknown handle type \"smooth\" (expected "
       "\"auto-clamped\", \"auto\", \"vector\", \"aligned\" or \"free\")"},
      {"handle_type_not_string",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][0]["type"][0] = 3; },
       {},
       "tracks[1].keys[0].handles[0].type[0]: not a string (got a number)"},
      {"handle_offset_missing",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][1].erase("in"); },
       {},
       "tracks[1].keys[0].handles[1].in: missing"},
      {"handle_offset_of_three",
       [](Json& j) {
         j["tracks"][1]["keys"][0]["handles"][1]["out"] = {0.5, 1, 2};
       },
       {},
       "tracks[1].keys[0].handles[1].out: expected an array of 2 elements, got 3"},
      {"handle_offset_not_number",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][1]["out"][1] = "up"; },
       {},
       "tracks[1].keys[0].handles[1].out[1]: not a number (got a string)"},
      {"in_handle_forward",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][1]["in"][0] = 0.5; },
       {},
       "tracks[1].keys[0].handles[1].in[0]: an in-handle points back in time: dt must be ≤ 0 "
       "(got 0.5)"},
      {"out_handle_backward",
       [](Json& j) { j["tracks"][1]["keys"][0]["handles"][1]["out"][0] = -0.25; },
       {},
       "tracks[1].keys[0].handles[1].out[0]: an out-handle points forward in time: dt must be ≥ "
       "0 (got -0.25)"},
      {"offset_on_a_computed_side",
       [](Json& j) {
         j["tracks"][1]["keys"][0]["handles"][0]["out"] = {0.1, 0};
       },
       {},
       "tracks[1].keys[0].handles[0].out: auto-clamped sides are computed from the keys and "
       "store no offset"},
      {"handles_on_a_quaternion_track",
       [](Json& j) {
         Json& key = j["tracks"][1]["keys"][0];
         j["tracks"][1]["rotation"] = "quaternion";
         j["tracks"][1]["keys"][1] = {{"t", 2}, {"q", {0, 0, 0, 1}}, {"interpolation", "linear"}};
         key.erase("xzx");
         key["q"] = {0, 0, 0, 1};
         key["interpolation"] = "linear";
       },
       {},
       "tracks[1].keys[0].handles: a quaternion track's keys have no Bézier handles"},
      {"interpolation_missing",
       [](Json& j) { j["tracks"][0]["keys"][0].erase("interpolation"); },
       {},
       "tracks[0].keys[0].interpolation: missing"},
      {"handles_missing", [](Json& j) { j.erase("ik_handles"); }, {}, "ik_handles: missing"},
      {"handle_unknown_bone",
       [](Json& j) { j["ik_handles"][1]["bone"] = "hand.L"; },
       {},
       "ik_handles[1].bone: \"hand.L\" is not in the rig, yet the rig's fingerprint matches"},
      {"handle_twice",
       [](Json& j) { j["ik_handles"][1]["bone"] = "shin"; },
       {},
       "ik_handles[1].bone: \"shin\" is listed twice (also at ik_handles[0].bone)"},
      {"handle_bone_missing",
       [](Json& j) { j["ik_handles"][0].erase("bone"); },
       {},
       "ik_handles[0].bone: missing"},
      {"pinned_not_boolean",
       [](Json& j) { j["ik_handles"][0]["pinned"] = 1; },
       {},
       "ik_handles[0].pinned: not a boolean (got a number)"},
      {"pinned_missing",
       [](Json& j) { j["ik_handles"][1].erase("pinned"); },
       {},
       "ik_handles[1].pinned: missing"},
      {"chain_missing",
       [](Json& j) { j["ik_handles"][1].erase("chain"); },
       {},
       "ik_handles[1].chain: missing"},
      {"chain_negative",
       [](Json& j) { j["ik_handles"][0]["chain"] = -1; },
       {},
       "ik_handles[0].chain: chain length must be ≥ 0 (0: up to the root)"},
      {"chain_fraction",
       [](Json& j) { j["ik_handles"][0]["chain"] = 1.5; },
       {},
       "ik_handles[0].chain: "},
      {"position_only_not_boolean",
       [](Json& j) { j["ik_handles"][1]["position_only"] = "yes"; },
       {},
       "ik_handles[1].position_only: not a boolean (got a string)"},
      {"position_only_missing",
       [](Json& j) { j["ik_handles"][0].erase("position_only"); },
       {},
       "ik_handles[0].position_only: missing"},
  };
}

class KeyframeFileBadInput : public ::testing::TestWithParam<BadKeys> {};

TEST_P(KeyframeFileBadInput, IsRefusedWithFileAndJsonPath) {
  const BadKeys& bad = GetParam();
  std::string text = bad.text;
  if (text.empty()) {
    Json file = BaseFile();
    bad.mutate(file);
    text = file.dump();
    for (const auto& [from, to] : bad.edits) {
      const size_t at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from << " not in " << text;
      text.replace(at, from.size(), to);
    }
  }
  const Result<KeyframeLoad> load = ReadKeyframeText(text, "walk.keys.json", MakeLeg());
  ASSERT_FALSE(load.ok());
  const std::string& message = load.error().message;
  EXPECT_EQ(message.rfind("walk.keys.json: ", 0), 0u) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Keyframe, KeyframeFileBadInput, ::testing::ValuesIn(BadFiles()),
                         [](const ::testing::TestParamInfo<BadKeys>& param_info) {
                           return param_info.param.name;
                         });

TEST(KeyframeFileTable, TheBaseFileIsValid) {
  const Result<KeyframeLoad> load =
      ReadKeyframeText(BaseFile().dump(), "walk.keys.json", MakeLeg());
  ASSERT_TRUE(load.ok()) << load.error().message;
  EXPECT_EQ(load->document.clip.KeyCount(), 5);
  EXPECT_EQ(load->document.handles, (std::vector<rig::IkHandleSetup>{{2, true}, {1, false}}));
}

}  // namespace
}  // namespace marionette::io
