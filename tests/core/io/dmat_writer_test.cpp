#include "core/io/dmat_writer.h"

#include <gtest/gtest.h>

#include <string>

#include "core/io/dmat_reader.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

class DmatWriterTest : public ::testing::Test {
 protected:
  std::string dir_ = testing::MakeTempDir("dmat-writer");
};

TEST_F(DmatWriterTest, WritesColsRowsThenColumnByColumn) {
  Eigen::MatrixXd matrix(2, 3);
  matrix << 1, 0.5, -2,  // row 0
      0.1, 3, 1e-20;     // row 1
  EXPECT_EQ(DmatText(matrix),
            "3 2\n"
            "1\n0.10000000000000001\n"  // column 0
            "0.5\n3\n"                  // column 1
            "-2\n9.9999999999999995e-21\n");
}

TEST_F(DmatWriterTest, RoundTripIsExact) {
  Eigen::MatrixXd matrix(4, 3);
  matrix << 1.0 / 3.0, 0, 1, 2.0 / 3.0, 1e-300, -0.25, 0.1, 0.2, 0.7, 123456.789, 1e10, -7e-17;
  const std::string path = dir_ + "/w.dmat";
  const Status status = WriteDmat(matrix, path);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const Result<Eigen::MatrixXd> back = ReadDmat(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, matrix);
}

TEST_F(DmatWriterTest, MatrixWithoutColumnsReadsBack) {
  EXPECT_EQ(DmatText(Eigen::MatrixXd(3, 0)), "0 3\n");
  const std::string path = dir_ + "/none.dmat";
  ASSERT_TRUE(WriteDmat(Eigen::MatrixXd(3, 0), path).ok());
  const Result<Eigen::MatrixXd> back = ReadDmat(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->rows(), 3);
  EXPECT_EQ(back->cols(), 0);
}

TEST_F(DmatWriterTest, ErrorNamesTheFile) {
  const Status status = WriteDmat(Eigen::MatrixXd::Ones(1, 1), dir_ + "/missing/w.dmat");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("w.dmat"), std::string::npos) << status.error().message;
}

}  // namespace
}  // namespace marionette::io
