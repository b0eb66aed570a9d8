// End to end: saves that survive a kill. A real `marionette` editor saves a keyframe file of
// more than 20 MB (a long clip on the default character) and is sent SIGKILL at random moments
// during the save, kTries times; each time the file on disk must be either the old file or the
// complete new one, byte for byte, and the next start must leave no temporary file behind. The
// same holds for `marionette export` and `marionette eval` outputs (io::WriteFileAtomic).
#include <random>

#include "core/animation/track.h"
#include "core/io/write_file_atomic.h"
#include "tests/gl/editor_e2e.h"

namespace marionette {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Put(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Temporary files of writes of `path` (".<name>.tmp-*") in its folder.
int Temporaries(const std::string& path) {
  const std::string prefix = "." + fs::path(path).filename().string() + ".tmp-";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path())) {
    if (entry.path().filename().string().starts_with(prefix)) ++count;
  }
  return count;
}

// The default character with a key on every bone at every frame of 5,400 frames (3:45 at 24
// fps), each a slow wave of its own: more than 20 MB as a keyframe file.
std::string WriteLongClip(const std::string& keys_path, const std::string& out) {
  Result<edit::OpenedDocument> opened = edit::OpenDocument(keys_path);
  EXPECT_TRUE(opened.ok());
  const edit::Document& document = *opened->document;
  edit::DocumentState state = document.state();
  constexpr int kFrames = 5400;
  state.range.end_frame = kFrames - 1;
  state.clip.tracks.clear();
  for (int b = 0; b < document.bone_count(); ++b) {
    animation::Track track;
    track.bone = b;
    for (int f = 0; f < kFrames; ++f) {
      animation::Key key;
      key.time = f / state.range.fps;
      const double phase = 0.01 * f + 0.37 * b;
      key.xzx = Vec3(3 * std::sin(phase), 4 * std::sin(1.3 * phase), 2 * std::cos(phase));
      track.keys.push_back(key);
    }
    state.clip.tracks.push_back(std::move(track));
  }
  const edit::Document long_document(document.rig(), std::move(state), out, document.rig_path());
  EXPECT_TRUE(edit::SaveDocument(long_document, out).ok());
  return Slurp(out);
}

// Kills per run: each costs about 3 s (a start and a 1.4 s save); twelve spread the kill over
// the whole save (delays up to 1.5 × its duration) within the CI's time.
constexpr int kTries = 12;

class KillDuringSaveEndToEnd : public EditorEndToEnd {
 protected:
  void BeforeStart() override {
    long_ = dir_ + "/long.keys.json";
    old_ = WriteLongClip(keys_, long_);
    keys_ = long_;  // the editor opens the long clip
  }

  // Starts the editor on the old file and makes one change (Alt+I deletes the keys at frame 0),
  // then presses Ctrl+S. `temporaries` gets the temporary files of the file once it has started.
  void StartAndSave(int* temporaries = nullptr) {
    ASSERT_NO_FATAL_FAILURE(Start());
    ASSERT_TRUE(WaitFor([](const json& r) { return r["handles"].size() == 4; }));
    if (temporaries != nullptr) *temporaries = Temporaries(long_);
    Xdo("key alt+i");
    ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == true; }));
    Xdo("key ctrl+s");
  }

  std::string long_, old_;
};

TEST_F(KillDuringSaveEndToEnd, TheFileIsTheOldOrTheNewOneAndNoTemporaryOutlivesTheNextStart) {
  ASSERT_GT(old_.size(), 20u << 20) << "the long clip must be over 20 MB";
  // The reference: one save left to finish gives the new bytes, and how long a save takes.
  Kill();
  const auto start = std::chrono::steady_clock::now();
  ASSERT_NO_FATAL_FAILURE(StartAndSave());
  const auto pressed = std::chrono::steady_clock::now();
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();
  const double save_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pressed).count();
  const std::string new_bytes = Slurp(long_);
  ASSERT_NE(new_bytes, old_);
  std::printf(
      "kill during save: old %zu bytes, new %zu bytes, a save took %.0f ms (start %.0f ms)\n",
      old_.size(), new_bytes.size(), save_ms,
      std::chrono::duration<double, std::milli>(pressed - start).count());

  std::mt19937 random(20261220);
  std::uniform_real_distribution<double> delay(0.0, 1.5 * save_ms);
  int olds = 0, news = 0, temporaries_left = 0;
  for (int attempt = 1; attempt <= kTries; ++attempt) {
    Kill();
    Put(long_, old_);
    int left = -1;
    ASSERT_NO_FATAL_FAILURE(StartAndSave(&left));
    EXPECT_EQ(left, 0) << "try " << attempt << ": the start cleans up what the last kill left";
    const int ms = static_cast<int>(delay(random));
    Sleep(ms);
    Kill();
    const std::string on_disk = Slurp(long_);
    const bool is_old = on_disk == old_, is_new = on_disk == new_bytes;
    const int temps = Temporaries(long_);
    std::printf("try %2d: SIGKILL %4d ms after Ctrl+S: %s, %d temporary file%s\n", attempt, ms,
                is_old   ? "old file"
                : is_new ? "new file"
                         : "NEITHER",
                temps, temps == 1 ? "" : "s");
    EXPECT_TRUE(is_old || is_new) << "try " << attempt << ": " << on_disk.size() << " bytes";
    olds += is_old;
    news += is_new;
    temporaries_left += temps;
  }
  // The next start removes what a killed save left.
  Put(long_, old_);
  ASSERT_NO_FATAL_FAILURE(Start());
  ASSERT_TRUE(WaitFor([](const json& r) { return r["handles"].size() == 4; }));
  EXPECT_EQ(Temporaries(long_), 0);
  std::printf(
      "%d tries: %d old, %d new, %d temporary files left by kills, 0 after the next start\n",
      kTries, olds, news, temporaries_left);
}

// `marionette export` and `marionette eval` killed while writing: the old output or the new.
TEST(KillDuringWrite, ExportAndEvalOutputsAreTheOldOrTheNewOne) {
  const std::string dir = testing::MakeTempDir("kill-write");
  const std::string keys = app::DefaultCharacterPath();
  const struct {
    std::string output, command;
  } verbs[] = {
      {dir + "/wave.glb", "export '" + keys + "' -o '" + dir + "/wave.glb'"},
      {dir + "/eval.json",
       "eval '" + keys + "' --time 0 --time 0.5 --time 1 -o '" + dir + "/eval.json'"},
  };
  std::mt19937 random(7);
  for (const auto& verb : verbs) {
    const std::string old_bytes = "an older output\n";
    Put(verb.output, old_bytes);
    ASSERT_EQ(testing::RunMarionette(verb.command).exit_code, 0);
    const std::string new_bytes = Slurp(verb.output);
    const auto start = std::chrono::steady_clock::now();
    Put(verb.output, old_bytes);
    ASSERT_EQ(testing::RunMarionette(verb.command).exit_code, 0);
    const double run_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::uniform_real_distribution<double> delay(0.8 * run_ms, 1.05 * run_ms);
    for (int attempt = 1; attempt <= 5; ++attempt) {
      Put(verb.output, old_bytes);
      std::fflush(stdout);  // the child must not print what is buffered here
      const pid_t pid = fork();
      if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        execl("/bin/sh", "sh", "-c", ("exec '" MARIONETTE_EXECUTABLE "' " + verb.command).c_str(),
              nullptr);
        _exit(127);
      }
      const int ms = static_cast<int>(delay(random));
      Sleep(ms);
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      const std::string on_disk = Slurp(verb.output);
      const bool is_old = on_disk == old_bytes, is_new = on_disk == new_bytes;
      std::printf("%s try %d: SIGKILL %d ms after the start (a run takes %.0f ms): %s\n",
                  fs::path(verb.output).filename().c_str(), attempt, ms, run_ms,
                  is_old   ? "old file"
                  : is_new ? "new file"
                           : "NEITHER");
      EXPECT_TRUE(is_old || is_new) << verb.output << " try " << attempt;
    }
    io::RemoveStaleTemporaries(verb.output);
    EXPECT_EQ(Temporaries(verb.output), 0);
  }
}

}  // namespace
}  // namespace marionette
