#include "core/io/eval_json_writer.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/json_writer.h"

namespace marionette::io {
namespace {

TEST(EvalJsonWriter, WritesTheVersionOneLayout) {
  EvalDocument doc;
  doc.input = "arm \"1\".json";
  doc.stride = 2;
  doc.bones = {{"root", -1}, {"hand", 0}};
  doc.meshes = {{"arm", 3, -1, -1}};
  EvalSample sample;
  sample.time = 0.1;
  Affine t = Affine::Identity();
  t.translation() = Vec3(1, 2, 3);
  sample.bone_transforms = {Affine::Identity(), t};
  sample.tips = {Vec3(0, 0, 0), Vec3(1.0 / 3.0, 0, 0)};
  MatX3d positions(2, 3);
  positions << 1, 2, 3, 4, 5, 6;
  sample.positions = {positions};
  doc.samples = {sample};
  const std::string text = WriteEvalJson(doc);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "marionette-eval");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["input"], "arm \"1\".json");
  EXPECT_EQ(j["bones"][1]["name"], "hand");
  EXPECT_EQ(j["bones"][1]["parent"], 0);
  EXPECT_EQ(j["meshes"][0]["vertex_count"], 3);
  EXPECT_FALSE(j["meshes"][0].contains("node"));
  EXPECT_EQ(j["samples"][0]["time"].get<double>(), 0.1);
  const std::vector<double> row_major = j["samples"][0]["bone_transforms"][1];
  EXPECT_EQ(row_major, (std::vector<double>{1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3}));
  EXPECT_EQ(j["samples"][0]["tips"][1][0].get<double>(), 1.0 / 3.0);  // 17 digits round-trip
  EXPECT_NE(text.find("0.33333333333333331"), std::string::npos);
  EXPECT_EQ(j["samples"][0]["positions"][0].size(), 6u);
}

TEST(EvalJsonWriter, RestSampleHasNullTimeAndNoVerticesOmitsPositions) {
  EvalDocument doc;
  doc.with_vertices = false;
  EvalSample rest;
  rest.rest = true;
  doc.samples = {rest};
  const nlohmann::json j = nlohmann::json::parse(WriteEvalJson(doc));
  EXPECT_TRUE(j["samples"][0]["time"].is_null());
  EXPECT_FALSE(j["samples"][0].contains("positions"));
}

TEST(EvalJsonWriter, EscapesControlCharacters) {
  EXPECT_EQ(JsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
}

}  // namespace
}  // namespace marionette::io
