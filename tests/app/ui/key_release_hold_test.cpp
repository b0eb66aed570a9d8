#include "app/ui/key_release_hold.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace marionette::app {
namespace {

// Runs `hold` and records what it passes on, as (key, action) pairs.
struct Recorder {
  KeyReleaseHold hold;
  std::vector<std::pair<int, int>> passed;
  KeyReleaseHold::Forward Forward() {
    return [this](const KeyEvent& e) { passed.emplace_back(e.key, e.action); };
  }
  void Key(int key, int action) { hold.OnKey({key, 0, action, 0}, Forward()); }
  void Frame() { hold.BeginFrame(Forward()); }
};

using Passed = std::vector<std::pair<int, int>>;

TEST(KeyReleaseHold, ATapBetweenTwoFramesIsSeenDownForOneFrame) {
  Recorder r;
  r.Frame();
  r.Key(GLFW_KEY_ENTER, GLFW_PRESS);
  r.Key(GLFW_KEY_ENTER, GLFW_RELEASE);  // before any frame saw it down: held
  EXPECT_EQ(r.passed, (Passed{{GLFW_KEY_ENTER, GLFW_PRESS}}));
  r.Frame();  // this frame sees Enter down
  EXPECT_EQ(r.passed, (Passed{{GLFW_KEY_ENTER, GLFW_PRESS}}));
  r.Frame();  // and the next one up
  EXPECT_EQ(r.passed, (Passed{{GLFW_KEY_ENTER, GLFW_PRESS}, {GLFW_KEY_ENTER, GLFW_RELEASE}}));
  r.Frame();
  EXPECT_EQ(r.passed.size(), 2U);
}

TEST(KeyReleaseHold, AReleaseAfterAFrameSawTheKeyPassesAtOnce) {
  Recorder r;
  r.Key(GLFW_KEY_A, GLFW_PRESS);
  r.Frame();
  r.Key(GLFW_KEY_A, GLFW_REPEAT);
  r.Key(GLFW_KEY_A, GLFW_RELEASE);
  EXPECT_EQ(
      r.passed,
      (Passed{{GLFW_KEY_A, GLFW_PRESS}, {GLFW_KEY_A, GLFW_REPEAT}, {GLFW_KEY_A, GLFW_RELEASE}}));
}

TEST(KeyReleaseHold, APressAfterAHeldReleaseLetsTheReleaseGoFirst) {
  Recorder r;
  r.Key(GLFW_KEY_BACKSPACE, GLFW_PRESS);
  r.Key(GLFW_KEY_BACKSPACE, GLFW_RELEASE);
  r.Frame();                              // sees Backspace down
  r.Key(GLFW_KEY_BACKSPACE, GLFW_PRESS);  // a second tap before the release was due
  EXPECT_EQ(r.passed, (Passed{{GLFW_KEY_BACKSPACE, GLFW_PRESS},
                              {GLFW_KEY_BACKSPACE, GLFW_RELEASE},
                              {GLFW_KEY_BACKSPACE, GLFW_PRESS}}));
  r.Key(GLFW_KEY_BACKSPACE, GLFW_RELEASE);  // held again
  r.Frame();
  r.Frame();
  EXPECT_EQ(r.passed.back(), (std::pair<int, int>{GLFW_KEY_BACKSPACE, GLFW_RELEASE}));
  EXPECT_EQ(r.passed.size(), 4U);
}

TEST(KeyReleaseHold, ModifiersOfAChordAreHeldWithTheirKey) {
  Recorder r;  // Ctrl+A tapped between two frames: both seen down together for a frame
  r.Key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
  r.Key(GLFW_KEY_A, GLFW_PRESS);
  r.Key(GLFW_KEY_A, GLFW_RELEASE);
  r.Key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
  EXPECT_EQ(r.passed.size(), 2U);
  r.Frame();
  EXPECT_EQ(r.passed.size(), 2U);
  r.Frame();
  EXPECT_EQ(r.passed, (Passed{{GLFW_KEY_LEFT_CONTROL, GLFW_PRESS},
                              {GLFW_KEY_A, GLFW_PRESS},
                              {GLFW_KEY_A, GLFW_RELEASE},
                              {GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE}}));
}

}  // namespace
}  // namespace marionette::app
