#include "core/io/eval_binary_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

namespace marionette::io {
namespace {

// Two samples (the second at 0.5 s) of two bones and one mesh of two written vertices, with
// distinct numbers everywhere.
EvalDocument SmallDocument() {
  EvalDocument d;
  d.input = "small.json";
  d.bones = {{"root", -1}, {"arm", 0}};
  d.meshes = {{"mesh", 2, -1, -1}};
  for (int s = 0; s < 2; ++s) {
    EvalSample sample;
    sample.time = 0.5 * s;
    for (int b = 0; b < 2; ++b) {
      Affine t = Affine::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) t.matrix()(r, c) = 100 * s + 10 * b + 4 * r + c + 0.25;
      }
      sample.bone_transforms.push_back(t);
      sample.tips.emplace_back(s, b, 7.5);
    }
    MatX3d p(2, 3);
    p << 1 + s, 2, 3, 4, 5, 6 + s;
    sample.positions.push_back(p);
    d.samples.push_back(sample);
  }
  return d;
}

// The raw file's header and the float32 numbers of one array.
std::vector<float> RawArray(const std::string& raw, const nlohmann::json& header, size_t index) {
  const nlohmann::json& a = header["arrays"][index];
  std::vector<float> values(a["bytes"].get<size_t>() / sizeof(float));
  std::memcpy(values.data(),
              raw.data() + header["data_offset"].get<size_t>() + a["offset"].get<size_t>(),
              a["bytes"].get<size_t>());
  return values;
}

TEST(EvalBinaryWriter, RawHasAOneLineHeaderThenTheArraysInCOrder) {
  const std::string raw = WriteEvalRaw(SmallDocument(), EvalDtype::kFloat32);
  const size_t line_end = raw.find('\n');
  const nlohmann::json header = nlohmann::json::parse(raw.substr(0, line_end));
  EXPECT_EQ(header["format"], "marionette-eval");
  EXPECT_EQ(header["dtype"], "float32");
  EXPECT_EQ(header["data_offset"].get<size_t>() % 64, 0u);
  EXPECT_EQ(header["data_offset"].get<size_t>(), line_end + 1);
  ASSERT_EQ(header["arrays"].size(), 4u);
  EXPECT_EQ(header["arrays"][1]["name"], "bone_transforms");
  EXPECT_EQ(header["arrays"][1]["shape"], nlohmann::json::parse("[2, 2, 3, 4]"));
  EXPECT_EQ(header["arrays"][3]["shape"], nlohmann::json::parse("[2, 2, 3]"));
  const std::vector<float> times = RawArray(raw, header, 0);
  EXPECT_EQ(times, (std::vector<float>{0.0f, 0.5f}));
  const std::vector<float> transforms = RawArray(raw, header, 1);
  ASSERT_EQ(transforms.size(), 48u);
  EXPECT_EQ(transforms[0], 0.25f);                                // sample 0, bone 0, (0, 0)
  EXPECT_EQ(transforms[12 + 4 * 2 + 3], 10 + 4 * 2 + 3 + 0.25f);  // sample 0, bone 1, (2, 3)
  EXPECT_EQ(transforms[24], 100.25f);                             // sample 1, bone 0, (0, 0)
  EXPECT_EQ(RawArray(raw, header, 2)[3 * 3 + 1], 1.0f);           // sample 1, bone 1, y
  EXPECT_EQ(RawArray(raw, header, 3), (std::vector<float>{1, 2, 3, 4, 5, 6, 2, 2, 3, 4, 5, 7}));
  EXPECT_EQ(raw.size(), header["data_offset"].get<size_t>() + (2 + 48 + 12 + 12) * sizeof(float));
}

// The npz members are the arrays as .npy files in float64, and the header; a rest sample's time
// is NaN; without vertices there is no positions array.
TEST(EvalBinaryWriter, NpzHoldsOneNpyPerArrayAndTheHeader) {
  EvalDocument d = SmallDocument();
  d.samples.resize(1);
  d.samples[0].rest = true;
  d.with_vertices = false;
  Result<std::string> npz = WriteEvalNpz(d, EvalDtype::kFloat64);
  ASSERT_TRUE(npz.ok());
  for (const char* name : {"times.npy", "bone_transforms.npy", "tips.npy", "header.json"}) {
    EXPECT_NE(npz->find(name), std::string::npos) << name;
  }
  EXPECT_EQ(npz->find("positions_0.npy"), std::string::npos);
  const size_t times = npz->find("\x93NUMPY");
  ASSERT_NE(times, std::string::npos);
  const size_t length = static_cast<unsigned char>((*npz)[times + 8]) |
                        static_cast<unsigned char>((*npz)[times + 9]) << 8;
  double t = 0;
  std::memcpy(&t, npz->data() + times + 10 + length, sizeof(t));
  EXPECT_TRUE(std::isnan(t));
}

}  // namespace
}  // namespace marionette::io
