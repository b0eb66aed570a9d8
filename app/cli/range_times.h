// The sample times of `eval --range START:END:STEP` (seconds).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"

namespace marionette::cli {

// More samples than this are refused (one range would otherwise fill memory).
inline constexpr long kMaxRangeSamples = 10'000'000;

// START + k·STEP for k = 0, 1, … while ≤ END (each computed from k, so rounding never
// accumulates; END itself is the last when it lies on the grid within 1e-9 of STEP). Errors
// (their message is what follows "--range TEXT: "): "not START:END:STEP (three finite numbers of
// seconds)", "STEP must be positive", "END is before START", "more than 10000000 samples".
Result<std::vector<double>> RangeTimes(const std::string& text);

}  // namespace marionette::cli
