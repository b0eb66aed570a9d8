// How every `--help` is laid out: CLI11's layout with its text wrapped to 96 columns. A command's
// description is a summary line, then (after a newline) the details; the list of verbs shows
// the summary only. A single newline inside an option's help is a space, so the source may break
// lines anywhere.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace marionette::cli {

// `text` with its runs of white space (newlines included) as single spaces, broken into lines
// of at most `width` characters (a longer word stands alone).
std::string WrapText(const std::string& text, size_t width);

class HelpFormatter : public CLI::Formatter {
 public:
  static constexpr size_t kWidth = 96;  // columns
  HelpFormatter();

  std::string make_description(const CLI::App* app) const override;
  std::string make_subcommand(const CLI::App* sub) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
  std::string make_footer(const CLI::App* app) const override;
  // "usage: marionette VERB INPUT [--time T]... -o OUT|-": every option in the order declared,
  // required ones bare, the others in brackets, "..." after those that repeat; the root lists its
  // own options, then "marionette VERB ...".
  std::string make_usage(const CLI::App* app, std::string name) const override;
};

}  // namespace marionette::cli
