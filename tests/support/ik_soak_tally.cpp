#include "tests/support/ik_soak_tally.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace marionette::testing {
namespace {

void KeepFailure(const std::string& line, std::vector<std::string>* failures) {
  if (failures->size() < IkSoakTally::kMaxFailures) failures->push_back(line);
}

}  // namespace

void IkSoakTally::Add(const RandomIkProblem& problem, const IkSoakOutcome& o) {
  ++problems;
  non_finite += o.non_finite > 0;
  limit_violations += o.limit_violations > 0;
  energy_increases += o.energy_increased;
  energy_misreports += o.energy_misreported;
  rises_within_tolerance += o.rose_within_tolerance;
  ++stop_reasons[static_cast<size_t>(o.stop_reason)];
  wall_microseconds.push_back(o.wall_microseconds);
  std::string failure = o.failure;
  if (o.budget_microseconds > 0) {
    const double wall_over = o.wall_microseconds - o.budget_microseconds;
    const double cpu_over = o.cpu_microseconds - o.budget_microseconds;
    cpu_overshoots.push_back(cpu_over);
    over_budget_wall += wall_over > slack_microseconds;
    const double least_cpu_over = o.least_cpu_microseconds - o.budget_microseconds;
    over_budget_cpu += cpu_over > slack_microseconds;
    over_budget_cpu_every_time += least_cpu_over > slack_microseconds;
    max_overshoot_least_cpu = std::max(max_overshoot_least_cpu, least_cpu_over);
    if (wall_over > max_overshoot_wall) {
      max_overshoot_wall = wall_over;
      worst_wall_index = o.index;
    }
    if (cpu_over > max_overshoot_cpu) {
      max_overshoot_cpu = cpu_over;
      worst_cpu_index = o.index;
    }
    if (least_cpu_over > slack_microseconds && failure.empty()) {
      failure = "CPU time " + std::to_string(o.least_cpu_microseconds) + " µs in each of " +
                std::to_string(o.timing_attempts) + " timings";
    }
  }
  if (!failure.empty()) KeepFailure(DescribeRandomIkProblem(problem) + ": " + failure, &failures);
}

void IkSoakTally::Merge(const IkSoakTally& other) {
  if (other.max_overshoot_wall > max_overshoot_wall) {
    max_overshoot_wall = other.max_overshoot_wall;
    worst_wall_index = other.worst_wall_index;
  }
  if (other.max_overshoot_cpu > max_overshoot_cpu) {
    max_overshoot_cpu = other.max_overshoot_cpu;
    worst_cpu_index = other.worst_cpu_index;
  }
  problems += other.problems;
  non_finite += other.non_finite;
  limit_violations += other.limit_violations;
  energy_increases += other.energy_increases;
  energy_misreports += other.energy_misreports;
  rises_within_tolerance += other.rises_within_tolerance;
  over_budget_wall += other.over_budget_wall;
  over_budget_cpu += other.over_budget_cpu;
  over_budget_cpu_every_time += other.over_budget_cpu_every_time;
  max_overshoot_least_cpu = std::max(max_overshoot_least_cpu, other.max_overshoot_least_cpu);
  for (size_t k = 0; k < stop_reasons.size(); ++k) stop_reasons[k] += other.stop_reasons[k];
  wall_microseconds.insert(wall_microseconds.end(), other.wall_microseconds.begin(),
                           other.wall_microseconds.end());
  cpu_overshoots.insert(cpu_overshoots.end(), other.cpu_overshoots.begin(),
                        other.cpu_overshoots.end());
  for (const std::string& line : other.failures) KeepFailure(line, &failures);
}

double IkSoakTally::SolveSeconds() const {
  return std::accumulate(wall_microseconds.begin(), wall_microseconds.end(), 0.0) * 1e-6;
}

double IkSoakTally::Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const double n = static_cast<double>(values.size());
  const double rank = std::clamp(std::ceil(q * n), 1.0, n);  // 1-based
  const auto kth = values.begin() + static_cast<std::ptrdiff_t>(rank) - 1;
  std::nth_element(values.begin(), kth, values.end());
  return *kth;
}

void IkSoakTally::Print(std::FILE* out, const std::string& title, double seconds) const {
  std::fprintf(out, "%s\n", title.c_str());
  std::fprintf(out, "problems: %ld\n", problems);
  std::fprintf(out, "seconds: %.1f\n", seconds);
  std::fprintf(out, "problems/s: %.0f\n",
               seconds > 0 ? static_cast<double>(problems) / seconds : 0);
  std::fprintf(out, "non-finite results: %ld\n", non_finite);
  std::fprintf(out, "limit violations: %ld\n", limit_violations);
  std::fprintf(out, "energy increases: %ld\n", energy_increases);
  std::fprintf(out, "energy misreported: %ld\n", energy_misreports);
  std::fprintf(out, "energy rises within the tolerance: %ld\n", rises_within_tolerance);
  std::fprintf(out, "over budget + %.0f us (wall): %ld\n", slack_microseconds, over_budget_wall);
  std::fprintf(out, "over budget + %.0f us (CPU, first timing): %ld\n", slack_microseconds,
               over_budget_cpu);
  std::fprintf(out, "over budget + %.0f us (CPU, every timing): %ld\n", slack_microseconds,
               over_budget_cpu_every_time);
  std::fprintf(out, "max overshoot (wall): %.1f us (problem %llu)\n", max_overshoot_wall,
               static_cast<unsigned long long>(worst_wall_index));
  std::fprintf(out, "max overshoot (CPU, first timing): %.1f us (problem %llu)\n",
               max_overshoot_cpu, static_cast<unsigned long long>(worst_cpu_index));
  std::fprintf(out, "max overshoot (CPU, least of the timings): %.1f us\n",
               max_overshoot_least_cpu);
  for (size_t k = 0; k < stop_reasons.size(); ++k) {
    std::fprintf(out, "stop %s: %ld\n",
                 std::string(ik::StopReasonName(static_cast<ik::StopReason>(k))).c_str(),
                 stop_reasons[k]);
  }
  std::fprintf(out, "solve time median / p99 / max: %.1f / %.1f / %.1f us\n",
               Quantile(wall_microseconds, 0.5), Quantile(wall_microseconds, 0.99),
               Quantile(wall_microseconds, 1.0));
  if (!cpu_overshoots.empty()) {
    std::fprintf(out, "CPU time minus budget p99 / p99.9 / max: %.1f / %.1f / %.1f us\n",
                 Quantile(cpu_overshoots, 0.99), Quantile(cpu_overshoots, 0.999),
                 Quantile(cpu_overshoots, 1.0));
  }
  for (const std::string& line : failures) std::fprintf(out, "failed: %s\n", line.c_str());
}

}  // namespace marionette::testing
