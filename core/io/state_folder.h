// Where Marionette keeps its state between runs (the XDG Base Directory rule for state data):
// $XDG_STATE_HOME/marionette when XDG_STATE_HOME is an absolute path, else
// $HOME/.local/state/marionette; "" when neither is known (no HOME), and then nothing is kept.
#pragma once

#include <string>

namespace marionette::io {

// The folder's path; it need not exist yet.
std::string StateFolder();

}  // namespace marionette::io
