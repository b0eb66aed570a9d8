// Every verb run as a real process on fixed inputs (tests/data/golden/verbs.cases), its whole
// result compared with a golden file: the exit code, standard output and error, and each file it
// writes. Text up to 4 KiB is kept verbatim; a larger or binary stream by its size and FNV-1a
// hash, so no shared data is copied. PNG images are compared by pixel, since their bytes come from
// the GL driver. MARIONETTE_UPDATE_GOLDEN=1 rewrites the golden files instead of checking them.
// The files were made by a build for one instruction set and CPU model
// (golden/instruction_set.txt); a build for another one may round the last digit otherwise (FMA,
// vector width, tuning), so there numbers are compared within 1e-9 (relative) and hashed streams by
// their label only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/png_image.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette::cli {
namespace {

namespace fs = std::filesystem;

const std::string kGoldenDir = std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/golden";
constexpr size_t kVerbatimLimit = 4 * 1024;

struct GoldenCase {
  std::string name;
  std::string arguments;  // with {shared}, {data} and {out} still in place
};

void PrintTo(const GoldenCase& golden, std::ostream* out) { *out << golden.name; }

std::vector<GoldenCase> ReadCases() {
  std::vector<GoldenCase> cases;
  std::ifstream in(kGoldenDir + "/verbs.cases");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    GoldenCase golden;
    words >> golden.name;
    std::getline(words >> std::ws, golden.arguments);
    cases.push_back(golden);
  }
  return cases;
}

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Timings are the only output that may differ between two runs: "seconds": 0.0012 (ik) and
// " in 0.0263 s" (weights) read as "*".
std::string MaskTimings(const std::string& text) {
  static const std::regex seconds("(\"seconds\": )[-+0-9.eE]+");
  static const std::regex took("( in )[-+0-9.eE]+( s)");
  return std::regex_replace(std::regex_replace(text, seconds, "$1*"), took, "$1*$2");
}

uint64_t Fnv1a64(const std::string& bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ull;
  return hash;
}

// One stream as it appears in a golden file: "--- LABEL" and the text, or one line with its size
// and hash.
std::string DescribeStream(const std::string& label, const std::string& bytes) {
  const bool binary = bytes.find('\0') != std::string::npos;
  if (!binary && bytes.size() <= kVerbatimLimit) {
    std::string text = "--- " + label + " (" + std::to_string(bytes.size()) + " bytes)\n" + bytes;
    return bytes.empty() || bytes.back() == '\n' ? text : text + "\n--- (no final newline)\n";
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(Fnv1a64(bytes)));
  return "--- " + label + ": " + std::to_string(bytes.size()) + " bytes, FNV-1a 64 " + hash + "\n";
}

using testing::Image;
using testing::ReadPng;

// The drawn image against its golden copy: same size, and at most 0.5 % of the pixels differing by
// more than 8 levels in a channel (rasterisation rounding of another driver build).
void ExpectSameImage(const std::string& actual_path, const std::string& golden_path) {
  const Image actual = ReadPng(actual_path), golden = ReadPng(golden_path);
  ASSERT_FALSE(golden.rgb.empty()) << "no golden image " << golden_path;
  ASSERT_EQ(actual.width, golden.width);
  ASSERT_EQ(actual.height, golden.height);
  int differing = 0;
  for (size_t p = 0; p + 2 < actual.rgb.size(); p += 3) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs |= std::abs(actual.rgb[p + c] - golden.rgb[p + c]) > 8;
    differing += differs ? 1 : 0;
  }
  EXPECT_LE(differing, actual.width * actual.height / 200) << actual_path << " vs " << golden_path;
}

// The instruction set this build was compiled for, as far as it changes floating-point rounding.
std::string InstructionSet() {
  std::string isa;
#if defined(__AVX512F__)
  isa += " avx512f";
#endif
#if defined(__AVX2__)
  isa += " avx2";
#endif
#if defined(__FMA__)
  isa += " fma";
#endif
#if defined(__aarch64__)
  isa += " aarch64";
#endif
  // -march=native also tunes for the CPU model, which changes the code (and so the last digit).
#if defined(__skylake_avx512__)
  isa += " skylake-avx512";
#elif defined(__cascadelake__)
  isa += " cascadelake";
#elif defined(__cooperlake__)
  isa += " cooperlake";
#elif defined(__icelake_server__)
  isa += " icelake-server";
#elif defined(__sapphirerapids__)
  isa += " sapphirerapids";
#elif defined(__znver4__)
  isa += " znver4";
#elif defined(__znver3__)
  isa += " znver3";
#endif
  return isa.empty() ? "baseline\n" : isa.substr(1) + "\n";
}

// A hashed stream's size and hash left out: "--- NAME: (hashed)".
std::string WithoutHashes(const std::string& text) {
  static const std::regex hashed(": [0-9]+ bytes, FNV-1a 64 [0-9a-f]{16}");
  return std::regex_replace(text, hashed, ": (hashed)");
}

// A verbatim stream's size left out: "--- NAME (N bytes)" (a number printed with one digit more
// or less, which rounding on another instruction set gives, changes it).
std::string WithoutSizes(const std::string& text) {
  static const std::regex size("(\n--- [^\n]*)\\([0-9]+ bytes\\)");
  return std::regex_replace("\n" + text, size, "$1(sized)").substr(1);
}

// `actual` equals `golden` except that numbers may differ by 1e-9 of their size (or 1e-12), and
// so the streams' sizes.
void ExpectSameUpToRounding(const std::string& actual, const std::string& golden) {
  static const std::regex number("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?");
  const std::string a = WithoutSizes(WithoutHashes(actual)),
                    g = WithoutSizes(WithoutHashes(golden));
  EXPECT_EQ(std::regex_replace(a, number, "#"), std::regex_replace(g, number, "#"));
  std::sregex_iterator next_a(a.begin(), a.end(), number), next_g(g.begin(), g.end(), number);
  for (const std::sregex_iterator end; next_a != end && next_g != end; ++next_a, ++next_g) {
    const double x = std::stod(next_a->str()), y = std::stod(next_g->str());
    ASSERT_NEAR(x, y, 1e-12 + 1e-9 * std::abs(y)) << next_a->str() << " vs " << next_g->str();
  }
}

bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

class VerbGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(VerbGolden, OutputMatchesTheGoldenFile) {
  const GoldenCase& golden = GetParam();
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  if (golden.arguments.rfind("render", 0) == 0 && !HasDisplay()) GTEST_SKIP() << "no display";
  const std::string out = testing::MakeTempDir("golden");
  std::string arguments = ReplaceAll(golden.arguments, "{shared}", "../shared/data");
  arguments = ReplaceAll(ReplaceAll(arguments, "{data}", "tests/data"), "{out}", out);
  const testing::CommandResult run =
      testing::RunMarionette(arguments, "cd '" + std::string(MARIONETTE_SOURCE_DIR) + "' &&");
  std::string actual = "exit " + std::to_string(run.exit_code) + "\n";
  actual += DescribeStream("stdout", MaskTimings(ReplaceAll(run.out, out, "{out}")));
  actual += DescribeStream("stderr", MaskTimings(ReplaceAll(run.err, out, "{out}")));
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(out)) files.push_back(entry);
  std::sort(files.begin(), files.end());
  const bool update = std::getenv("MARIONETTE_UPDATE_GOLDEN") != nullptr;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    if (file.extension() == ".png") {
      const std::string golden_png = kGoldenDir + "/" + golden.name + "." + name;
      actual +=
          "--- " + name + ": an image, compared by pixel with " + golden.name + "." + name + "\n";
      if (update) fs::copy_file(file, golden_png, fs::copy_options::overwrite_existing);
      ExpectSameImage(file.string(), golden_png);
      continue;
    }
    actual += DescribeStream(name, MaskTimings(Slurp(file.string())));
  }
  const std::string golden_path = kGoldenDir + "/" + golden.name + ".golden";
  const std::string isa_path = kGoldenDir + "/instruction_set.txt";
  if (update) std::ofstream(golden_path, std::ios::binary) << actual;
  if (update) std::ofstream(isa_path) << InstructionSet();
  if (Slurp(isa_path) == InstructionSet()) {
    EXPECT_EQ(actual, Slurp(golden_path)) << "marionette " << arguments;
  } else {
    ExpectSameUpToRounding(actual, Slurp(golden_path));
  }
}

INSTANTIATE_TEST_SUITE_P(Verbs, VerbGolden, ::testing::ValuesIn(ReadCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
                           return param_info.param.name;
                         });

// Every golden file belongs to a case, so a renamed case leaves nothing stale behind.
TEST(VerbGoldenFiles, EachGoldenFileHasACase) {
  std::vector<std::string> names;
  for (const GoldenCase& golden : ReadCases()) names.push_back(golden.name);
  ASSERT_GE(names.size(), 40u);
  for (const fs::directory_entry& entry : fs::directory_iterator(kGoldenDir)) {
    const std::string file = entry.path().filename().string();
    const std::string extension = entry.path().extension().string();
    if (extension != ".golden" && extension != ".png") continue;
    const std::string name = file.substr(0, file.find('.'));
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << file;
  }
}

}  // namespace
}  // namespace marionette::cli
