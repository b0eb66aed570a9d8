#include "core/edit/open_document.h"

#include <gtest/gtest.h>

#include "core/animation/sample_track.h"
#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

TEST(OpenDocument, SeedRigAnimationOpensAsAClip) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<OpenedDocument> opened = OpenDocument(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const Document& doc = *opened->document;
  EXPECT_EQ(doc.state().clip.tracks.size(), 5u);
  EXPECT_EQ(doc.state().clip.KeyCount(), 32);
  EXPECT_EQ(doc.state().range.fps, 24.0);
  EXPECT_EQ(doc.state().range.end_frame, 144);  // 6 s
  EXPECT_NEAR(doc.PoseAt(0.5)[6].z(), -360.0, 1e-12);
}

TEST(OpenDocument, IkConstraintsBecomeHandlesAndBadFilesFail) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  Result<OpenedDocument> lamp = OpenDocument(testing::SharedDataPath("seed-rigs/ikea-lamp.json"));
  ASSERT_TRUE(lamp.ok());
  ASSERT_EQ(lamp->document->state().handles.size(), 1u);
  EXPECT_EQ(lamp->document->state().handles[0].bone, 4);
  EXPECT_EQ(lamp->document->state().range.end_frame, 48);
  Result<OpenedDocument> missing = OpenDocument("/nonexistent/rig.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("rig.json"), std::string::npos);
}

}  // namespace
}  // namespace marionette::edit
