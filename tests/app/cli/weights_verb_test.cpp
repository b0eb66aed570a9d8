// `marionette weights` run as a real process: the DMAT it writes holds the bone heat weights the
// core computes, reads back as a seed rig's weights file, and bad usage gets one clear line.
#include <gtest/gtest.h>

#include <string>

#include "app/ui/default_character_path.h"
#include "core/edit/open_rig_file.h"
#include "core/io/dmat_reader.h"
#include "core/io/seed_rig_writer.h"
#include "core/skinning/bone_heat_weights.h"
#include "tests/support/rig_builders.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

TEST(WeightsVerb, WritesTheBoneHeatWeightsOfTheDefaultCharacter) {
  const std::string input = app::DefaultCharacterPath();
  const std::string out = testing::MakeTempDir("weights") + "/auto.dmat";
  const testing::CommandResult run =
      testing::RunMarionette("weights '" + input + "' -o '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("21832 vertices, up to 8 influences each"), std::string::npos) << run.err;
  const Result<Eigen::MatrixXd> written = io::ReadDmat(out);
  ASSERT_TRUE(written.ok()) << written.error().message;

  Result<io::RigFile> loaded = edit::OpenRigFile(input, {.automatic_weights = true, .choice = {}});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const rig::Rig& rig = loaded->rig;
  const Result<rig::SkinWeights> expected = skinning::BoneHeatWeights(rig.mesh, rig.skeleton);
  ASSERT_TRUE(expected.ok()) << expected.error().message;
  const Eigen::MatrixXd dense = expected->ToDense(rig.skeleton);
  ASSERT_EQ(written->rows(), rig.mesh.vertex_count());
  ASSERT_EQ(written->cols(), dense.cols());
  EXPECT_EQ(*written, dense);  // 17 significant digits: exact
  EXPECT_LE((written->rowwise().sum().array() - 1).abs().maxCoeff(), 1e-12);
  EXPECT_GE(written->minCoeff(), 0.0);
}

TEST(WeightsVerb, BadUsageAndARigWithoutAMesh) {
  testing::CommandResult run = testing::RunMarionette("weights");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing INPUT"), std::string::npos) << run.err;
  run = testing::RunMarionette("weights rig.json -o out.txt");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("the output must end in .dmat (got \"out.txt\")"), std::string::npos)
      << run.err;
  run = testing::RunMarionette("weights /nonexistent/rig.json -o out.dmat");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("rig.json: file not found"), std::string::npos) << run.err;

  rig::Rig bare;  // a skeleton and no mesh
  bare.name = "bare";
  bare.skeleton = testing::MakeChain(2, 1.0);
  const std::string dir = testing::MakeTempDir("weights-bare");
  ASSERT_TRUE(io::WriteSeedRig(bare, {}, dir + "/bare.json").ok());
  run = testing::RunMarionette("weights '" + dir + "/bare.json' -o '" + dir + "/w.dmat'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bare.json: the rig has no mesh"), std::string::npos) << run.err;
  run = testing::RunMarionette("weights --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: marionette weights INPUT -o OUT.dmat"), std::string::npos);
}

}  // namespace
}  // namespace marionette
