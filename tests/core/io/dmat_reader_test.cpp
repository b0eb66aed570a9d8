#include "core/io/dmat_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/core/io/reader_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using testing::BadInput;
using testing::WriteTestFile;

TEST(DmatReader, ReadsColumnByColumn) {
  const std::string dir = testing::MakeTempDir("dmat");
  // 3 columns, 2 rows; values in any whitespace layout.
  const std::string path = WriteTestFile(dir, "m.dmat", "3 2\n1 2\n3\t4 -5.5\r\n\n6e-3\n");
  const Result<Eigen::MatrixXd> m = ReadDmat(path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->rows(), 2);
  ASSERT_EQ(m->cols(), 3);
  const Eigen::MatrixXd expected = (Eigen::MatrixXd(2, 3) << 1, 3, -5.5, 2, 4, 6e-3).finished();
  EXPECT_EQ(*m, expected);
}

TEST(DmatReader, EmptyColumns) {
  const std::string dir = testing::MakeTempDir("dmat");
  const Result<Eigen::MatrixXd> m = ReadDmat(WriteTestFile(dir, "e.dmat", "0 4\n"));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->rows(), 4);
  EXPECT_EQ(m->cols(), 0);
}

TEST(DmatReader, ParseDmatReadsTextInMemory) {
  const Result<Eigen::MatrixXd> m = ParseDmat("2 2\n1 2 3 4\n", "memory.dmat");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(*m, (Eigen::MatrixXd(2, 2) << 1, 3, 2, 4).finished());
  const Result<Eigen::MatrixXd> bad = ParseDmat("2 2\n1 2 3\n", "memory.dmat");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "memory.dmat: expected 4 values (cols * rows), found 3");
}

TEST(DmatReader, SharedRobotArmWeightsAreRigid) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.dmat");
  const Result<Eigen::MatrixXd> m = ReadDmat(testing::SharedDataPath("seed-rigs/robot-arm.dmat"));
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->rows(), 4646);
  ASSERT_EQ(m->cols(), 6);
  for (Eigen::Index r = 0; r < m->rows(); ++r) {
    ASSERT_EQ(m->row(r).sum(), 1.0) << "row " << r;
    ASSERT_EQ(m->row(r).maxCoeff(), 1.0) << "row " << r;
    ASSERT_EQ(m->row(r).minCoeff(), 0.0) << "row " << r;
  }
}

std::vector<BadInput> BadDmatInputs() {
  return {
      {"non_numeric", "2 2\n1\n2\nabc\n4\n", "line 4: value 'abc' is not a number"},
      {"short", "2 3\n1 2 3\n4 5\n", "bad.dmat: expected 6 values (cols * rows), found 5"},
      {"missing_header", "", "line 1: missing header 'cols rows'"},
      {"blank_first_line", "\n2 2\n1 2 3 4\n", "line 1: missing header 'cols rows'"},
      {"one_number_header", "4\n1 2 3 4\n", "line 1: header must be two integers 'cols rows'"},
      {"non_integer_header", "2 1.5\n1 2 3\n", "line 1: header must be two integers"},
      {"negative_dimensions", "-2 3\n", "line 1: negative dimensions"},
      {"binary", "0 0\n2 2\n", "line 1: binary DMAT is not supported"},
      {"nan", "1 3\n0.5\nnan\n1\n", "line 3: value 'nan' is not finite"},
      {"inf", "1 2\n-inf 0\n", "line 2: value '-inf' is not finite"},
      {"overflow", "1 2\n1e999 0\n", "line 2: value '1e999' is out of range"},
      {"too_many_values", "1 2\n1\n2\n3\n",
       "line 4: more values than the header's cols * rows = 2"},
      {"huge_dimensions", "100000000 100000000\n1\n", "line 1: dimensions too large"},
      // Found by fuzz_dmat: cols * rows overflowed int64 (undefined behaviour) before the check.
      {"dimensions_product_overflows", "3392233723 40368547223\n", "line 1: dimensions too large"},
  };
}

class DmatReaderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(DmatReaderBadInput, FailsWithFileAndLine) {
  const std::string dir = testing::MakeTempDir("dmat-bad");
  const Result<Eigen::MatrixXd> m = ReadDmat(WriteTestFile(dir, "bad.dmat", GetParam().content));
  ASSERT_FALSE(m.ok());
  const std::string& message = m.error().message;
  EXPECT_EQ(message.rfind("bad.dmat: ", 0), 0u) << message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << GetParam().expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, DmatReaderBadInput, ::testing::ValuesIn(BadDmatInputs()),
                         testing::BadInputName);

TEST(DmatReader, MissingFile) {
  const Result<Eigen::MatrixXd> m = ReadDmat(testing::MakeTempDir("dmat") + "/none.dmat");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "none.dmat: file not found");
}

}  // namespace
}  // namespace marionette::io
