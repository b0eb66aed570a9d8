// Autosave's cost to the editor (core/edit/autosave.h): what the editor's thread pays per write
// (SnapshotForRecovery: a copy of the keys, the handles and the skeleton) against what the writer
// thread pays (the keyframe text, then an atomic write flushed to disk), on the default character
// with its wave clip, and on a long clip (a key on every bone at every frame of 5,400 frames: the
// 22 MB file of the kill-during-save test). The requirement: no frame stalls by more than 2 ms
// at the default character's size. Results: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "core/character/default_character.h"
#include "core/edit/editor.h"
#include "core/edit/recovery_store.h"
#include "core/io/keyframe_file.h"

namespace marionette {
namespace {

// The default character, built once (bone heat takes seconds).
const character::DefaultCharacter& Character() {
  static const character::DefaultCharacter character = [] {
    Result<character::DefaultCharacter> made = character::MakeDefaultCharacter();
    if (!made.ok()) std::abort();
    return std::move(made).value();
  }();
  return character;
}

// A key on every bone at every one of `frames` frames (24 fps), each bone a slow wave.
animation::Clip LongClip(int bones, int frames) {
  animation::Clip clip;
  clip.name = "long";
  for (int b = 0; b < bones; ++b) {
    animation::Track track;
    track.bone = b;
    for (int f = 0; f < frames; ++f) {
      animation::Key key;
      key.time = f / 24.0;
      const double phase = 0.01 * f + 0.37 * b;
      key.xzx = Vec3(3 * std::sin(phase), 4 * std::sin(1.3 * phase), 2 * std::cos(phase));
      track.keys.push_back(key);
    }
    clip.tracks.push_back(std::move(track));
  }
  return clip;
}

// An editor on the default character with the wave clip (frames = 0) or a long clip.
std::unique_ptr<edit::Editor> MakeEditor(int frames) {
  const character::DefaultCharacter& c = Character();
  edit::DocumentState state;
  state.clip = frames == 0 ? c.clip : LongClip(c.rig.skeleton.size(), frames);
  state.range.fps = 24;
  state.range.end_frame = frames == 0 ? 96 : frames - 1;
  state.handles = c.handles;
  const std::string folder = std::filesystem::temp_directory_path().string();
  return std::make_unique<edit::Editor>(std::make_unique<edit::Document>(
      c.rig, std::move(state), folder + "/autosave-bench.keys.json"));
}

std::string RecoveryFile() {
  return (std::filesystem::temp_directory_path() / "autosave-bench-recovery.keys.json").string();
}

void BM_Snapshot(benchmark::State& state) {
  const std::unique_ptr<edit::Editor> editor = MakeEditor(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    edit::RecoverySnapshot snapshot = edit::SnapshotForRecovery(*editor, RecoveryFile());
    benchmark::DoNotOptimize(snapshot);
  }
}

void BM_RecoveryText(benchmark::State& state) {
  const std::unique_ptr<edit::Editor> editor = MakeEditor(static_cast<int>(state.range(0)));
  const edit::RecoverySnapshot snapshot = edit::SnapshotForRecovery(*editor, RecoveryFile());
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = io::WriteKeyframeText(snapshot.keys, snapshot.skeleton);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_WriteRecovery(benchmark::State& state) {
  const std::unique_ptr<edit::Editor> editor = MakeEditor(static_cast<int>(state.range(0)));
  const edit::RecoverySnapshot snapshot = edit::SnapshotForRecovery(*editor, RecoveryFile());
  for (auto _ : state) {
    if (!edit::WriteRecovery(snapshot).ok()) state.SkipWithError("write failed");
  }
  std::filesystem::remove(RecoveryFile());
}

// Arguments: 0 = the wave clip, 5400 = the long clip (frames).
BENCHMARK(BM_Snapshot)->Arg(0)->Arg(5400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RecoveryText)->Arg(0)->Arg(5400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WriteRecovery)->Arg(0)->Arg(5400)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
