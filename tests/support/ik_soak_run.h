// Runs a range of IK soak problems (docs/RELIABILITY.md, "IK soak"): each problem solved by the
// fast solver, and the seed solver on the subset of ik_soak_settings.h, every result checked.
#pragma once

#include <cstdint>

#include "tests/support/ik_soak_settings.h"
#include "tests/support/ik_soak_tally.h"

namespace marionette::testing {

struct IkSoakTallies {
  IkSoakTally fast;  // every problem
  IkSoakTally seed;  // the seed solver's subset
};

// Problems first, …, first + count − 1 with the settings of ik_soak_settings.h and the fast
// solver's budget `budget_microseconds`, on `threads` threads (≥ 1; problem i on thread
// i mod threads, so the big rigs spread evenly). When `progress_every` > 0, a line on stderr
// after each that many problems of thread 0's share.
IkSoakTallies RunIkSoak(std::uint64_t first, std::uint64_t count, int threads,
                        double budget_microseconds = kIkSoakBudgetMicroseconds,
                        std::uint64_t progress_every = 0);

}  // namespace marionette::testing
