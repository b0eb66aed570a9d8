#include "tests/support/ik_soak_run.h"

#include <cstdio>
#include <thread>
#include <vector>

#include "tests/support/ik_soak_settings.h"

namespace marionette::testing {
namespace {

IkSoakTallies EmptyTallies() {
  IkSoakTallies tallies;
  tallies.fast.slack_microseconds = kIkSoakSlackMicroseconds;
  tallies.seed.slack_microseconds = kIkSoakSlackMicroseconds;
  return tallies;
}

// The problems first + offset, first + offset + stride, … below first + count.
IkSoakTallies RunShare(std::uint64_t first, std::uint64_t count, std::uint64_t offset,
                       std::uint64_t stride, double budget, std::uint64_t progress_every) {
  IkSoakTallies tallies = EmptyTallies();
  const ik::SeedSolverOptions seed_options = IkSoakSeedOptions();
  std::uint64_t done = 0;
  for (std::uint64_t k = offset; k < count; k += stride) {
    const RandomIkProblem p = MakeRandomIkProblem(first + k, budget);
    tallies.fast.Add(p, SoakFastSolver(p, kIkSoakSlackMicroseconds));
    if (IkSoakRunsSeedSolver(p.index, p.skeleton.size())) {
      tallies.seed.Add(p, SoakSeedSolver(p, seed_options));
    }
    if (progress_every > 0 && ++done % progress_every == 0) {
      std::fprintf(stderr, "%llu problems of %llu on this thread\n",
                   static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>((count - offset + stride - 1) / stride));
    }
  }
  return tallies;
}

}  // namespace

IkSoakTallies RunIkSoak(std::uint64_t first, std::uint64_t count, int threads,
                        double budget_microseconds, std::uint64_t progress_every) {
  const std::uint64_t stride = threads > 1 ? static_cast<std::uint64_t>(threads) : 1;
  std::vector<IkSoakTallies> shares(stride, EmptyTallies());
  std::vector<std::thread> workers;
  for (std::uint64_t t = 1; t < stride; ++t) {
    workers.emplace_back([&shares, first, count, t, stride, budget_microseconds] {
      shares[t] = RunShare(first, count, t, stride, budget_microseconds, 0);
    });
  }
  shares[0] = RunShare(first, count, 0, stride, budget_microseconds, progress_every);
  for (std::thread& worker : workers) worker.join();
  IkSoakTallies all = EmptyTallies();
  for (const IkSoakTallies& share : shares) {
    all.fast.Merge(share.fast);
    all.seed.Merge(share.seed);
  }
  return all;
}

}  // namespace marionette::testing
