#include "app/cli/help_formatter.h"

#include <sstream>

namespace marionette::cli {
namespace {

constexpr size_t kColumn = 24;  // where option help starts

std::string Summary(const std::string& description) {
  return description.substr(0, description.find('\n'));
}

std::string Details(const std::string& description) {
  const size_t newline = description.find('\n');
  return newline == std::string::npos ? "" : description.substr(newline + 1);
}

// How `option` stands in a usage line: "INPUT", "-o OUT|-", "[--time T]...", "[--bones]".
std::string UsageToken(const CLI::Option& option) {
  std::string token = option.get_name();
  if (!option.get_positional()) {
    token = option.get_snames().empty() ? "--" + option.get_lnames().front()
                                        : "-" + option.get_snames().front();
    if (!option.get_type_name().empty()) token += " " + option.get_type_name();
  }
  if (!option.get_required()) token = "[" + token + "]";
  if (option.get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll) token += "...";
  return token;
}

}  // namespace

std::string WrapText(const std::string& text, size_t width) {
  std::istringstream words(text);
  std::string word, out;
  size_t line = 0;  // characters on the current line
  while (words >> word) {
    if (line > 0 && line + 1 + word.size() > width) {
      out += '\n';
      line = 0;
    } else if (line > 0) {
      out += ' ';
      ++line;
    }
    out += word;
    line += word.size();
  }
  return out;
}

HelpFormatter::HelpFormatter() { column_width(kColumn); }

std::string HelpFormatter::make_description(const CLI::App* app) const {
  const std::string description = app->get_description();
  if (description.empty()) return "";
  const std::string details = Details(description);
  return WrapText(Summary(description), kWidth) + "\n" +
         (details.empty() ? "" : WrapText(details, kWidth) + "\n") + "\n";
}

std::string HelpFormatter::make_subcommand(const CLI::App* sub) const {
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(true), Summary(sub->get_description()),
                           kColumn);
  return out.str();
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  return WrapText(option->get_description(), kWidth - kColumn);
}

std::string HelpFormatter::make_usage(const CLI::App* app, std::string name) const {
  std::string usage = "usage: " + name;
  const size_t indent = usage.size() + 1;
  size_t line = usage.size();
  for (const CLI::Option* option : app->get_options()) {
    if (option == app->get_help_ptr()) continue;
    const std::string token = UsageToken(*option);
    if (line + 1 + token.size() > kWidth) {
      usage += "\n" + std::string(indent - 1, ' ');
      line = indent - 1;
    }
    usage += " " + token;
    line += 1 + token.size();
  }
  if (!app->get_subcommands({}).empty()) usage += "\n       " + name + " VERB ...";
  return usage + "\n";
}

std::string HelpFormatter::make_footer(const CLI::App* app) const {
  const std::string footer = app->get_footer();
  if (footer.empty()) return "";
  std::string out;
  std::istringstream lines(footer);
  for (std::string line; std::getline(lines, line);) out += WrapText(line, kWidth) + "\n";
  return out;
}

}  // namespace marionette::cli
