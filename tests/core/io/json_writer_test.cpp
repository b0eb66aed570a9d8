// JsonWriter: separators, the caller's line breaks, numbers that round-trip, escaping.
#include "core/io/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace marionette::io {
namespace {

TEST(JsonWriter, ItemsAreSeparatedByCommaAndSpace) {
  JsonWriter json;
  json.BeginObject().Key("a").Int(1).Key("b").BeginArray().Bool(true).Null().String("x");
  json.EndArray().Key("c").BeginObject().EndObject().EndObject();
  EXPECT_EQ(json.Finish(), "{\"a\": 1, \"b\": [true, null, \"x\"], \"c\": {}}\n");
}

TEST(JsonWriter, NewLineBreaksBeforeTheNextItemOrTheClosingBracket) {
  JsonWriter json;
  json.BeginObject().NewLine(1).Key("rows").BeginArray();
  json.NewLine(2).Vec3(Vec3(1, 2, 3)).NewLine(2).Vec3(Vec3(4, 5, 6)).NewLine(1).EndArray();
  json.NewLine(0).EndObject();
  EXPECT_EQ(json.Finish(), "{\n \"rows\": [\n  [1, 2, 3],\n  [4, 5, 6]\n ]\n}\n");
}

// 17 significant digits: every double reads back as the same double.
TEST(JsonWriter, NumbersReadBackExactly) {
  const double values[] = {0.1, 1.0 / 3.0, -2.5e-300, 6.123233995736766e-17, 1e21, -0.0};
  JsonWriter json;
  json.BeginArray();
  for (const double v : values) json.Number(v);
  json.EndArray();
  const std::string text = json.Finish();
  const nlohmann::json parsed = nlohmann::json::parse(text);
  for (size_t i = 0; i < std::size(values); ++i) {
    EXPECT_EQ(parsed[i].get<double>(), values[i]) << text;
  }
  EXPECT_EQ(text.find("-0]"), std::string::npos) << "−0 is written as 0: " << text;
}

TEST(JsonWriter, StringsAndKeysAreEscaped) {
  JsonWriter json;
  json.BeginObject().Key("a\"b").String("c\\d\n\te").EndObject();
  const std::string text = json.Finish();
  EXPECT_EQ(text, "{\"a\\\"b\": \"c\\\\d\\u000a\\u0009e\"}\n");
  EXPECT_EQ(nlohmann::json::parse(text)["a\"b"], "c\\d\n\te");
}

TEST(JsonWriter, AScalarAloneIsADocument) {
  JsonWriter json;
  json.Number(2.5);
  EXPECT_EQ(json.Finish(), "2.5\n");
}

}  // namespace
}  // namespace marionette::io
