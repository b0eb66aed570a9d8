// One command-line verb: its CLI11 subcommand, declared with the shared option groups
// (option_groups.h), and what runs it once the command line has been read.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

#include "app/cli/cli_args.h"

namespace marionette::cli {

struct Verb {
  CLI::App* command = nullptr;  // owned by the root CLI::App
  // The checks of option combinations, run once the command line is read (before CLI11's check
  // of required options, so that "missing INPUT" comes first); they throw CLI::ValidationError.
  std::function<void()> check = [] {};
  std::function<int()> run;  // returns the exit code (cli_args.h)
};

// A verb over an options struct: the subcommand `name` with `description` (a summary line, then
// the details) and `footer`; `declare` adds its options, `check` (or nullptr) judges their
// combination and `run` runs it.
template <typename Options>
Verb MakeVerb(CLI::App* root, const std::string& name, const std::string& description,
              void (*declare)(CLI::App*, Options*), void (*check)(const Options&),
              int (*run)(const Options&), const std::string& footer = ExitCodesText()) {
  CLI::App* command = root->add_subcommand(name, description);
  command->footer(footer);
  auto options = std::make_shared<Options>();
  declare(command, options.get());
  return {command,
          [options, check] {
            if (check != nullptr) check(*options);
          },
          [options, run] { return run(*options); }};
}

}  // namespace marionette::cli
