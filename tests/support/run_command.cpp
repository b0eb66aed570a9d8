#include "tests/support/run_command.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "tests/support/test_data.h"

namespace marionette::testing {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

CommandResult RunMarionette(const std::string& arguments, const std::string& environment) {
  const std::string dir = MakeTempDir("run");
  const std::string command = environment + " '" + MARIONETTE_EXECUTABLE + "' " + arguments + " >" +
                              dir + "/out 2>" + dir + "/err";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = Slurp(dir + "/out");
  result.err = Slurp(dir + "/err");
  return result;
}

}  // namespace marionette::testing
