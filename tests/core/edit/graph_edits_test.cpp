// Graph editor operations: placing keys and handles, handle types, ease presets, and 10,000
// random edits through the Editor that undo back to the exact document.
#include "core/edit/graph_edits.h"

#include <gtest/gtest.h>

#include <random>

#include "core/animation/key_handles.h"
#include "core/animation/sample_track.h"
#include "core/edit/editor.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

using animation::CurvePoint;
using animation::GraphPart;
using animation::GraphPoint;
using animation::HandleType;
using animation::Interpolation;
using animation::Key;
using animation::Track;

// Bone 1 of a 3-bone chain: keys at 0, 0.5, 1 s, Bézier with default (auto-clamped) handles.
DocumentState ThreeKeys() {
  DocumentState state;
  state.clip.tracks = {Track{1,
                             {Key{0, Vec3(0, 10, 0), Interpolation::kBezier},
                              Key{0.5, Vec3(20, 30, 0), Interpolation::kBezier},
                              Key{1, Vec3(0, 0, 5), Interpolation::kBezier}}}};
  return state;
}

TEST(GraphEdits, APointsPositionIsItsKeyOrItsHandle) {
  const DocumentState state = ThreeKeys();
  EXPECT_DOUBLE_EQ(GraphPointPosition(state.clip, {1, 0.5, 1, GraphPart::kKey})->value, 30);
  // Key 1 on θ1 is an extremum (0, 20, 0): its auto-clamped handles are flat, 1/6 s long.
  const CurvePoint out = *GraphPointPosition(state.clip, {1, 0.5, 0, GraphPart::kOutHandle});
  EXPECT_DOUBLE_EQ(out.time, 0.5 + 0.5 / 3);
  EXPECT_DOUBLE_EQ(out.value, 20);
  EXPECT_FALSE(GraphPointPosition(state.clip, {1, 0.25, 0, GraphPart::kKey}));
  EXPECT_FALSE(GraphPointPosition(state.clip, {0, 0, 0, GraphPart::kKey}));
}

TEST(GraphEdits, MovingAKeyPointMovesTheKeyAndOneChannel) {
  DocumentState state = ThreeKeys();
  const GraphPoint point{1, 0.5, 1, GraphPart::kKey};
  const std::vector<GraphPoint> moved = PlaceGraphPoints(&state, {&point, 1}, {{{0.61, 36}}}, 10);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_DOUBLE_EQ(moved[0].time, 0.6);  // snapped to a frame at 10 fps
  const Key& key = state.clip.tracks[0].keys[1];
  EXPECT_DOUBLE_EQ(key.time, 0.6);
  EXPECT_EQ(key.xzx, Vec3(20, 36, 0));  // only θ2 changed
}

TEST(GraphEdits, AKeyMovedOntoAnotherReplacesIt) {
  DocumentState state = ThreeKeys();
  const GraphPoint point{1, 0.5, 0, GraphPart::kKey};
  PlaceGraphPoints(&state, {&point, 1}, {{{1.0, 7}}}, 0);
  ASSERT_EQ(state.clip.tracks[0].keys.size(), 2u);
  EXPECT_EQ(state.clip.tracks[0].keys[1].xzx, Vec3(7, 30, 0));
}

TEST(GraphEdits, DraggingAHandleAlignsAndItsKeyFollowsAMove) {
  DocumentState state = ThreeKeys();
  const std::vector<GraphPoint> points = {{1, 0.5, 0, GraphPart::kOutHandle}};
  PlaceGraphPoints(&state, points, {{{0.7, 25}}}, 24);  // handles are not snapped
  const animation::ChannelHandles& handles = state.clip.tracks[0].keys[1].handles[0];
  EXPECT_EQ(handles.out_type, HandleType::kAligned);
  EXPECT_NEAR(handles.out.dt, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(handles.out.dv, 5);
  // Moving the key with its handle selected moves them together: the offset stays.
  const std::vector<GraphPoint> both = {{1, 0.5, 0, GraphPart::kKey},
                                        {1, 0.5, 0, GraphPart::kOutHandle}};
  const std::vector<GraphPoint> moved =
      PlaceGraphPoints(&state, both, {{{0.55, 21}, {0.75, 26}}}, 0);
  EXPECT_DOUBLE_EQ(moved[1].time, 0.55);
  EXPECT_NEAR(state.clip.tracks[0].keys[1].handles[0].out.dt, 0.2, 1e-15);
}

// A Catmull-Rom key's handle is its tangent: dragging it makes the segments on both sides
// Bézier, starting from the same curve, and the other side turns with it.
TEST(GraphEdits, DraggingACatmullRomHandleMakesItsSegmentBezier) {
  DocumentState state = ThreeKeys();
  for (Key& key : state.clip.tracks[0].keys) key.interpolation = Interpolation::kCatmullRom;
  const DocumentState before = state;
  const GraphPoint handle{1, 0.5, 1, GraphPart::kOutHandle};
  const CurvePoint at = *GraphPointPosition(state.clip, handle);
  // Key 1 on θ2 (10, 30, 0 at 0, 0.5, 1 s): the Catmull-Rom tangent (0 − 10) / 1 = −10 per s.
  EXPECT_DOUBLE_EQ(at.time, 0.5 + 0.5 / 3);
  EXPECT_DOUBLE_EQ(at.value, 30 - 10 * 0.5 / 3);
  PlaceGraphPoints(&state, {&handle, 1}, {{at}}, 0);  // grabbed, not moved: the same curve
  const std::vector<Key>& keys = state.clip.tracks[0].keys;
  EXPECT_EQ(keys[0].interpolation, Interpolation::kBezier);
  EXPECT_EQ(keys[1].interpolation, Interpolation::kBezier);
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.05 * i;
    EXPECT_TRUE(animation::SampleTrack(state.clip.tracks[0], t)
                    .isApprox(animation::SampleTrack(before.clip.tracks[0], t), 1e-12))
        << t;
  }
  PlaceGraphPoints(&state, {&handle, 1}, {{{at.time, at.value + 20}}}, 0);
  EXPECT_GT(animation::SampleTrack(state.clip.tracks[0], 0.6)[1],
            animation::SampleTrack(before.clip.tracks[0], 0.6)[1] + 1);
  EXPECT_LT(animation::SampleTrack(state.clip.tracks[0], 0.4)[1],  // the in-side dips
            animation::SampleTrack(before.clip.tracks[0], 0.4)[1] - 1);
  const animation::HandleOffset in_side =
      animation::EffectiveHandle(state.clip.tracks[0].keys, 1, 1, animation::HandleSide::kIn);
  const animation::HandleOffset out_side =
      animation::EffectiveHandle(state.clip.tracks[0].keys, 1, 1, animation::HandleSide::kOut);
  EXPECT_NEAR(in_side.dt * out_side.dv - in_side.dv * out_side.dt, 0, 1e-9);  // collinear
}

TEST(GraphEdits, HandleTypesOnKeysAndSides) {
  DocumentState state = ThreeKeys();
  const std::vector<GraphPoint> points = {{1, 0, 2, GraphPart::kKey},
                                          {1, 1, 1, GraphPart::kInHandle}};
  SetGraphHandleType(&state, points, HandleType::kVector);
  const std::vector<Key>& keys = state.clip.tracks[0].keys;
  EXPECT_EQ(keys[0].handles[2].in_type, HandleType::kVector);
  EXPECT_EQ(keys[0].handles[2].out_type, HandleType::kVector);
  EXPECT_EQ(keys[2].handles[1].in_type, HandleType::kVector);
  EXPECT_EQ(keys[2].handles[1].out_type, HandleType::kAutoClamped);
}

// Ease in on [0, 1] (θ2 from 10 to 30 at 0.5 s): the out-handle is flat 0.42 · 0.5 s long, the
// next key's in-handle points a third of the way back along the chord.
TEST(GraphEdits, EasePresetsSetHandleTypesAndLengths) {
  DocumentState state = ThreeKeys();
  state.clip.tracks[0].keys[0].interpolation = Interpolation::kLinear;
  const std::vector<KeyRef> first = {{1, 0}};
  ApplyEasePreset(&state, first, EasePreset::kEaseIn);
  const std::vector<Key>& keys = state.clip.tracks[0].keys;
  EXPECT_EQ(keys[0].interpolation, Interpolation::kBezier);
  EXPECT_EQ(keys[0].handles[1].out_type, HandleType::kFree);
  EXPECT_DOUBLE_EQ(keys[0].handles[1].out.dt, 0.21);
  EXPECT_DOUBLE_EQ(keys[0].handles[1].out.dv, 0);
  EXPECT_EQ(keys[1].handles[1].in_type, HandleType::kVector);
  // It starts slowly: a tenth of the way in time, well under a tenth of the way in value.
  const double early = animation::SampleTrack(state.clip.tracks[0], 0.05)[1];
  EXPECT_GT(early, 10);
  EXPECT_LT(early, 10 + 0.05 * 20);
  ApplyEasePreset(&state, first, EasePreset::kLinear);
  for (int i = 0; i <= 10; ++i) {  // a straight line again
    const double t = 0.05 * i;
    EXPECT_NEAR(animation::SampleTrack(state.clip.tracks[0], t)[1], 10 + 40 * t, 1e-12);
  }
  const std::vector<KeyRef> last = {{1, 1}};
  const DocumentState before = state;
  ApplyEasePreset(&state, last, EasePreset::kEaseOut);  // no segment after the last key
  EXPECT_EQ(state, before);
}

Key RotationKey(double time, const Vec3& xzx) {
  Key key{time, Vec3::Zero(), Interpolation::kLinear};
  key.rotation = Quat(kinematics::EulerAnglesToRotation(xzx)).coeffs();
  return key;
}

// A quaternion track that angle keys cannot represent is read-only: nothing changes it.
TEST(GraphEdits, LossyQuaternionTracksAreLeftAlone) {
  DocumentState state;
  state.clip.tracks = {Track{0, {RotationKey(0, {0, 0, 0}), RotationKey(1, {60, 45, 0})}, true}};
  const DocumentState before = state;
  const std::vector<GraphPoint> points = {{0, 0, 0, GraphPart::kKey}};
  EXPECT_FALSE(GraphPointPosition(state.clip, points[0]));
  PlaceGraphPoints(&state, points, {{{0.5, 10}}}, 0);
  SetGraphHandleType(&state, points, HandleType::kFree);
  const std::vector<KeyRef> keys = {{0, 0}};
  ApplyEasePreset(&state, keys, EasePreset::kEaseInOut);
  EXPECT_EQ(state, before);
}

// One that they represent exactly is edited as angles, and becomes an angle track.
TEST(GraphEdits, LosslessQuaternionTracksAreEditedAsAngles) {
  DocumentState state;
  state.clip.tracks = {Track{0, {RotationKey(0, {0, 20, 0}), RotationKey(1, {0, 80, 0})}, true}};
  const GraphPoint point{0, 1, 1, GraphPart::kKey};
  EXPECT_NEAR(GraphPointPosition(state.clip, point)->value, 80, 1e-9);
  PlaceGraphPoints(&state, {&point, 1}, {{{1, 90}}}, 0);
  const Track& track = state.clip.tracks[0];
  EXPECT_FALSE(track.quaternion);
  EXPECT_NEAR(track.keys[0].xzx[1], 20, 1e-9);
  EXPECT_EQ(track.keys[1].xzx[1], 90);
  EXPECT_EQ(track.keys[0].interpolation, Interpolation::kLinear);
}

// The points of bone 1's keys in `state`: every key and handle of every channel.
std::vector<GraphPoint> AllPoints(const animation::Clip& clip) {
  std::vector<GraphPoint> points;
  for (const Track& track : clip.tracks) {
    for (const Key& key : track.keys) {
      for (int c = 0; c < 3; ++c) {
        for (GraphPart part : {GraphPart::kKey, GraphPart::kInHandle, GraphPart::kOutHandle}) {
          points.push_back({track.bone, key.time, c, part});
        }
      }
    }
  }
  return points;
}

// One random graph editor edit through the Editor: a drag of some points (several updates, the
// last committed or cancelled), a handle type, an interpolation or an ease preset.
void RandomEdit(Editor* editor, std::mt19937* random) {
  std::uniform_real_distribution<double> unit(0, 1);
  const std::vector<GraphPoint> all = AllPoints(editor->document().state().clip);
  if (all.empty()) return;
  std::vector<GraphPoint>& selected = editor->selection().graph;
  selected.clear();
  for (int i = 0, n = 1 + static_cast<int>(unit(*random) * 3); i < n; ++i) {
    selected.push_back(all[static_cast<size_t>(unit(*random) * all.size()) % all.size()]);
  }
  const int kind = static_cast<int>(unit(*random) * 5);
  if (kind <= 1) {
    editor->BeginGraphDrag();
    std::vector<CurvePoint> targets;
    for (const GraphPoint& p : editor->GraphDragPoints()) {
      const std::optional<CurvePoint> at = GraphPointPosition(editor->document().state().clip, p);
      const CurvePoint from = at ? *at : CurvePoint{p.time, 0};
      targets.push_back(
          {from.time + (unit(*random) - 0.5) * 0.4, from.value + (unit(*random) - 0.5) * 60});
    }
    editor->UpdateGraphDrag(targets, unit(*random) < 0.5);
    if (unit(*random) < 0.8) {
      editor->CommitDrag();
    } else {
      editor->CancelDrag();
    }
  } else if (kind == 2) {
    editor->SetGraphHandleType(static_cast<HandleType>(static_cast<int>(unit(*random) * 5) % 5));
  } else if (kind == 3) {
    editor->SetKeyInterpolation(static_cast<Interpolation>(
        std::array{0, 1, 2, 4}[static_cast<size_t>(unit(*random) * 4) % 4]));
  } else {
    editor->ApplyEase(static_cast<EasePreset>(static_cast<int>(unit(*random) * 4) % 4));
  }
}

// Ten rounds of 1,000 random edits (the history keeps 1,000 steps): each round undone restores
// the exact state it began with, and redone gives back the exact state it reached.
TEST(GraphEdits, TenThousandRandomEditsUndoToTheExactDocument) {
  DocumentState state = ThreeKeys();
  state.clip.tracks.push_back(Track{2,
                                    {Key{0.25, Vec3(-30, 5, 90), Interpolation::kCatmullRom},
                                     Key{0.75, Vec3(10, -5, 45), Interpolation::kLinear},
                                     Key{2, Vec3(0, 0, 0), Interpolation::kStep}}});
  std::mt19937 random(2024);
  int steps = 0;
  for (int round = 0; round < 10; ++round) {
    rig::Rig rig;
    rig.skeleton = testing::MakeChain(3, 1.0);
    Editor editor(std::make_unique<Document>(std::move(rig), state, "graph.keys.json"));
    for (int i = 0; i < 1000; ++i) RandomEdit(&editor, &random);
    const DocumentState reached = editor.document().state();
    steps += static_cast<int>(editor.history().Labels().size());
    while (editor.Undo()) {
    }
    ASSERT_EQ(editor.document().state(), state) << "round " << round;
    while (editor.Redo()) {
    }
    ASSERT_EQ(editor.document().state(), reached) << "round " << round;
    state = reached;
  }
  EXPECT_GT(steps, 5000);  // most edits changed something
}

}  // namespace
}  // namespace marionette::edit
