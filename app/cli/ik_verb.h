// `marionette ik INPUT --target BONE=x,y,z ... -o OUT`: solve IK and report the pose (DESIGN §5).
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// args: everything after "ik". Returns the exit code (0, 1 or 2); messages go to stderr.
int RunIk(const std::vector<std::string>& args);

const char* IkHelp();

}  // namespace marionette::cli
