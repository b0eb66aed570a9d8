#include "app/cli/range_times.h"

#include <cmath>
#include <optional>

#include "app/cli/cli_args.h"

namespace marionette::cli {
namespace {

// The three fields of "a:b:c", parsed as numbers.
std::optional<std::vector<double>> Fields(const std::string& text) {
  std::vector<double> fields;
  size_t begin = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t end = i < 2 ? text.find(':', begin) : text.size();
    if (end == std::string::npos) return std::nullopt;
    const std::optional<double> v = ParseDouble(text.substr(begin, end - begin));
    if (!v) return std::nullopt;
    fields.push_back(*v);
    begin = end + 1;
  }
  return fields;
}

}  // namespace

Result<std::vector<double>> RangeTimes(const std::string& text) {
  const std::optional<std::vector<double>> fields = Fields(text);
  if (!fields) return Error{"not START:END:STEP (three finite numbers of seconds)"};
  const double start = (*fields)[0], end = (*fields)[1], step = (*fields)[2];
  if (!(step > 0)) return Error{"STEP must be positive"};
  if (end < start) return Error{"END is before START"};
  const double intervals = std::floor((end - start) / step + 1e-9);
  if (intervals + 1 > static_cast<double>(kMaxRangeSamples)) {
    return Error{"more than " + std::to_string(kMaxRangeSamples) + " samples"};
  }
  std::vector<double> times;
  const long last = static_cast<long>(intervals);
  for (long k = 0; k <= last; ++k) times.push_back(start + static_cast<double>(k) * step);
  // END on the grid (within 1e-9 of STEP, either side of it after rounding) is END exactly.
  if (std::abs(times.back() - end) <= 1e-9 * step) times.back() = end;
  return times;
}

}  // namespace marionette::cli
