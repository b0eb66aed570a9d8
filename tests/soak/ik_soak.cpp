// ik_soak: the full IK soak (docs/RELIABILITY.md, "IK soak"). Solves random IK problems
// (tests/support/random_ik_problem.h) with the fast solver, and a subset with the seed solver,
// checks every result (tests/support/ik_soak_check.h) and prints the counts. Built with the
// tests, not run by ctest (the CI test IkSoak.* runs the first 10^5 problems).
//
//   ik_soak [--count N] [--first K] [--threads T] [--budget-us B]
//
// N problems (default 10^6) from index K (default 0) on T threads (default: the hardware's),
// with the fast solver's wall-time budget B microseconds (default: the CI test's, 300).
// Exit status 0 when no check failed and no solve's CPU time ran past its budget by more than
// the slack in every timing (tests/support/ik_soak_tally.h), 1 otherwise, 2 on bad usage. Problem K
// alone: `ik_soak --first K --count 1`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "tests/support/ik_soak_run.h"
#include "tests/support/ik_soak_settings.h"

namespace {

struct Arguments {
  unsigned long long count = 1000000;
  unsigned long long first = 0;
  int threads = 0;  // 0: the hardware's
  double budget_microseconds = marionette::testing::kIkSoakBudgetMicroseconds;
};

bool ParseNumber(const char* text, unsigned long long* value) {
  char* end = nullptr;
  *value = std::strtoull(text, &end, 10);
  return end != text && *end == '\0';
}

bool Parse(int argc, char** argv, Arguments* args) {
  for (int k = 1; k < argc; k += 2) {
    if (k + 1 >= argc) return false;
    unsigned long long value = 0;
    if (!ParseNumber(argv[k + 1], &value)) return false;
    if (std::strcmp(argv[k], "--count") == 0) {
      args->count = value;
    } else if (std::strcmp(argv[k], "--first") == 0) {
      args->first = value;
    } else if (std::strcmp(argv[k], "--threads") == 0 && value >= 1 && value <= 1024) {
      args->threads = static_cast<int>(value);
    } else if (std::strcmp(argv[k], "--budget-us") == 0 && value >= 1) {
      args->budget_microseconds = static_cast<double>(value);
    } else {
      return false;
    }
  }
  return true;
}

bool Passed(const marionette::testing::IkSoakTally& t) {
  return t.non_finite == 0 && t.limit_violations == 0 && t.energy_increases == 0 &&
         t.energy_misreports == 0 && t.over_budget_cpu_every_time == 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  if (!Parse(argc, argv, &args)) {
    std::fprintf(stderr, "usage: ik_soak [--count N] [--first K] [--threads T] [--budget-us B]\n");
    return 2;
  }
  if (args.threads == 0) {
    args.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  std::printf("ik_soak --first %llu --count %llu --threads %d --budget-us %.0f (slack %.0f us)\n",
              args.first, args.count, args.threads, args.budget_microseconds,
              marionette::testing::kIkSoakSlackMicroseconds);
  const auto start = std::chrono::steady_clock::now();
  const marionette::testing::IkSoakTallies tallies = marionette::testing::RunIkSoak(
      args.first, args.count, args.threads, args.budget_microseconds, 100000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tallies.fast.Print(stdout, "fast solver:", seconds);
  tallies.seed.Print(stdout, "seed solver (the subset, no budget; seconds: its solves' sum):",
                     tallies.seed.SolveSeconds());
  return Passed(tallies.fast) && Passed(tallies.seed) ? 0 : 1;
}
