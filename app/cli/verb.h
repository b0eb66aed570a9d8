// One command-line verb: its CLI11 subcommand, declared with the shared option groups
// (option_groups.h), and what runs it once the command line has been read.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace marionette::cli {

struct Verb {
  CLI::App* command = nullptr;  // owned by the root CLI::App
  // The checks of option combinations, run once the command line is read (before CLI11's check
  // of required options, so that "missing INPUT" comes first); they throw CLI::ValidationError.
  std::function<void()> check = [] {};
  std::function<int()> run;  // returns the exit code (cli_args.h)
};

}  // namespace marionette::cli
