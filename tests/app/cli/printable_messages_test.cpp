// Error messages never carry raw bytes from a file to the terminal: control characters and bytes
// that are not UTF-8 come out escaped (\x1C), from real processes on corrupt files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette::cli {
namespace {

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// Every byte of `text` is printable ASCII or part of UTF-8 text, and it ends with one newline.
void ExpectPrintableLine(const std::string& text) {
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  for (size_t i = 0; i + 1 < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    EXPECT_TRUE(c >= 0x20 && c != 0x7F && c != 0xFF && c != 0xFE) << "byte " << i << ": " << +c;
  }
}

TEST(PrintableMessages, ACorruptGltfIsReportedWithItsBytesEscaped) {
  const std::string dir = testing::MakeTempDir("printable");
  const std::string file =
      WriteFile(dir, "bad.gltf",
                "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"name\": \"a\xff\xfe\"}]}");
  const testing::CommandResult result = testing::RunMarionette("info '" + file + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("bad.gltf"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("\\xFF"), std::string::npos) << result.err;  // ill-formed UTF-8
  ExpectPrintableLine(result.err);
}

TEST(PrintableMessages, ACorruptBvhIsReportedWithItsBytesEscaped) {
  const std::string dir = testing::MakeTempDir("printable");
  const std::string file = WriteFile(dir, "bad.bvh",
                                     "HIERARCHY\nROOT Hips\n{\n  OFF\x1b[2J\xc3SET 0 0 0\n"
                                     "  CHANNELS 3 Zrotation Xrotation Yrotation\n}\n");
  const testing::CommandResult result = testing::RunMarionette("info '" + file + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("bad.bvh: line 4"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("\\x1B[2J\\xC3"), std::string::npos) << result.err;
  ExpectPrintableLine(result.err);
}

}  // namespace
}  // namespace marionette::cli
