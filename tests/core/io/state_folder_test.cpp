#include "core/io/state_folder.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <optional>
#include <string>

namespace marionette::io {
namespace {

// Sets an environment variable for the scope (nullptr unsets it) and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value == nullptr) {
      unsetenv(name);
    } else {
      setenv(name, value, 1);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(StateFolder, XdgStateHomeWhenAbsoluteElseHomeLocalState) {
  {
    ScopedEnv xdg("XDG_STATE_HOME", "/var/ann/state"), home("HOME", "/home/ann");
    EXPECT_EQ(StateFolder(), "/var/ann/state/marionette");
  }
  {
    ScopedEnv xdg("XDG_STATE_HOME", "relative/state"), home("HOME", "/home/ann");
    EXPECT_EQ(StateFolder(), "/home/ann/.local/state/marionette");  // relative: ignored
  }
  {
    ScopedEnv xdg("XDG_STATE_HOME", nullptr), home("HOME", "/home/ann");
    EXPECT_EQ(StateFolder(), "/home/ann/.local/state/marionette");
  }
  {
    ScopedEnv xdg("XDG_STATE_HOME", nullptr), home("HOME", nullptr);
    EXPECT_EQ(StateFolder(), "");
  }
}

}  // namespace
}  // namespace marionette::io
