// IK solve time: the seed solver (the lecture's projected gradient descent,
// marionette::ik::SolveSeed) against the fast solver (damped least squares,
// marionette::ik::SolveFast) in the same run, on two shared seed rigs (robot-arm, ikea-lamp), a
// generated 60-bone chain and a generated 22-bone humanoid with four handles. Every rig has a fixed
// set of reachable targets: the handle tips of random in-limit poses (std::mt19937, fixed seed),
// each solved from the rest pose. Both solvers stop when every handle tip is within 1e-6 × the
// skeleton's rest size of its target.
//
// Before the Google Benchmark runs, main() solves every target once per solver with a
// std::chrono::steady_clock around each solve and prints per rig and solver the median and p99
// solve time, the iterations and the accuracy reached (docs/PERFORMANCE.md).
//
// The seed solver needs up to seconds per target, so it only gets the first kSeedTableTargets
// targets of each set in the table and the first BenchRig::seed_bench_targets in its benchmark;
// the fast solver gets all kTargets. Each benchmark repetition runs a fixed number of iterations
// (whole passes over its targets), so its mean is the mean over exactly those targets.
//
// Shared rigs are read from $MARIONETTE_SHARED_DATA, else ../shared/data, ../../shared/data or
// ../../../shared/data relative to the current directory; without them those benchmarks report
// "shared data not found".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "bench/shared_data.h"
#include "core/base/math_types.h"
#include "core/base/result.h"
#include "core/character/default_character.h"
#include "core/character/humanoid_skeleton.h"
#include "core/ik/drag_change_cap.h"
#include "core/ik/fast_solver.h"
#include "core/ik/ik_problem.h"
#include "core/ik/ik_result.h"
#include "core/ik/seed_solver.h"
#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/transformed_tips.h"
#include "core/rig/bone.h"
#include "core/rig/make_bone.h"
#include "core/rig/skeleton.h"
#include "tests/support/rig_builders.h"

namespace marionette {
namespace {

constexpr int kTargets = 200;                  // targets per rig (all of them for the fast solver)
constexpr int kSeedTableTargets = 20;          // targets the seed solver gets in the table
constexpr int kFastBenchPasses = 5;            // passes over the targets per fast benchmark run
constexpr double kToleranceInRigSizes = 1e-6;  // worst handle-tip distance / rest size
constexpr int kSeedMaxIterations = 100'000;    // large enough for the seed to reach the tolerance
constexpr double kSampleLimitDegrees = 180;    // random poses stay within ±this on every channel

// One benchmarked rig: a skeleton, its handle bones and the fixed target set.
struct BenchRig {
  std::string name;
  std::string error;  // non-empty: the rig could not be loaded, its benchmarks are skipped
  rig::Skeleton skeleton;
  std::vector<int> handle_bones;       // skeleton indices of the handled tips
  std::vector<ik::IkProblem> targets;  // kTargets problems, targets in posed space (rig units)
  std::vector<Vec3> rest;              // #bones zeros: the start pose, degrees
  double tolerance = 0;                // rig units
  int seed_bench_targets = 0;          // targets per BM_Seed run (≤ kSeedTableTargets)
  // Dragging only: per handle its chain length (none: 0, to the root), the pins a drag holds,
  // and the poses whose tips the drag's path runs through (none: RandomPose).
  std::vector<int> handle_chains;
  std::vector<ik::IkPin> pins;
  std::function<std::vector<Vec3>(std::mt19937&)> drag_pose;
};

// ---------------------------------------------------------------------------------------------
// Rigs

// A uniformly random pose within the limits (each channel capped to ±kSampleLimitDegrees).
std::vector<Vec3> RandomPose(const rig::Skeleton& skeleton, std::mt19937& rng) {
  std::vector<Vec3> xzx(static_cast<size_t>(skeleton.size()));
  for (int i = 0; i < skeleton.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double lo = std::max(skeleton.bone(i).xzx_min[c], -kSampleLimitDegrees);
      const double hi = std::min(skeleton.bone(i).xzx_max[c], kSampleLimitDegrees);
      xzx[static_cast<size_t>(i)][c] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  return xzx;
}

// Tips of every bone in pose `xzx` (degrees), posed space.
std::vector<Vec3> Tips(const rig::Skeleton& skeleton, const std::vector<Vec3>& xzx) {
  return kinematics::TransformedTips(skeleton, kinematics::PosedTransforms(skeleton, xzx));
}

// Fills the target set, the rest pose and the tolerance of a loaded rig.
void MakeTargets(BenchRig* r, unsigned seed, int seed_bench_targets) {
  std::mt19937 rng(seed);
  for (int t = 0; t < kTargets; ++t) {
    const std::vector<Vec3> tips = Tips(r->skeleton, RandomPose(r->skeleton, rng));
    ik::IkProblem problem;
    for (int bone : r->handle_bones) {
      problem.handles.push_back({bone, tips[static_cast<size_t>(bone)], 1.0});
    }
    r->targets.push_back(std::move(problem));
  }
  r->rest.assign(static_cast<size_t>(r->skeleton.size()), Vec3::Zero());
  r->tolerance = kToleranceInRigSizes * r->skeleton.RestSize();
  r->seed_bench_targets = seed_bench_targets;
}

// A shared seed rig with one handle: the bone of its ik_constraints, or else its last bone.
BenchRig SharedRig(const std::optional<std::filesystem::path>& data, const std::string& name,
                   bool use_ik_constraints, unsigned seed, int seed_bench_targets) {
  BenchRig r;
  r.name = name;
  if (!data) {
    r.error = "shared data not found";
    return r;
  }
  Result<io::RigFile> loaded = io::ReadSeedRig((*data / "seed-rigs" / (name + ".json")).string());
  if (!loaded.ok()) {
    r.error = loaded.error().message;
    return r;
  }
  r.skeleton = loaded->rig.skeleton;
  if (use_ik_constraints && !loaded->ik_handles.empty()) {
    r.handle_bones = {loaded->ik_handles.front().bone};
  } else {
    r.handle_bones = {r.skeleton.size() - 1};
  }
  MakeTargets(&r, seed, seed_bench_targets);
  return r;
}

std::vector<BenchRig> MakeRigs() {
  const std::optional<std::filesystem::path> data = bench::FindSharedData();
  std::vector<BenchRig> rigs;
  rigs.push_back(SharedRig(data, "robot-arm", false, 1001, 20));
  rigs.push_back(SharedRig(data, "ikea-lamp", true, 1002, 20));
  BenchRig chain;
  chain.name = "chain-60";
  chain.skeleton = testing::MakeChain(60, 1.0 / 60, 170);  // total length 1, ±170° per channel
  chain.handle_bones = {59};
  MakeTargets(&chain, 1003, 20);
  rigs.push_back(std::move(chain));
  BenchRig humanoid;
  humanoid.name = "humanoid";
  humanoid.skeleton = testing::MakeTPoseHumanoid();
  for (const char* bone : {"hand_l", "hand_r", "foot_l", "foot_r"}) {
    humanoid.handle_bones.push_back(humanoid.skeleton.FindBone(bone));
  }
  MakeTargets(&humanoid, 1004, 4);  // its seed solves take up to ~15 s each
  rigs.push_back(std::move(humanoid));
  return rigs;
}

// The default character's left hand dragged as the editor drags it: its handle reaches up to
// the clavicle (or, `to_root`, up to the hips), both feet planted, along the tips of random
// in-limit poses of the upper arm, forearm and hand (the rest of the body at rest), so every
// target is reachable by the arm. Drag table only.
BenchRig DefaultCharacterHand(bool to_root) {
  BenchRig r;
  r.name = to_root ? "character-chain0" : "character-hand";
  r.skeleton = character::HumanoidSkeleton();
  r.handle_bones = {r.skeleton.FindBone("hand.L")};
  r.handle_chains = {to_root ? 0 : character::kHandChain};
  for (const char* foot : {"foot.L", "foot.R"}) {
    r.pins.push_back({r.skeleton.FindBone(foot), true, character::kFootChain});
  }
  r.rest.assign(static_cast<size_t>(r.skeleton.size()), Vec3::Zero());
  r.tolerance = kToleranceInRigSizes * r.skeleton.RestSize();
  const rig::Skeleton skeleton = r.skeleton;
  r.drag_pose = [skeleton](std::mt19937& rng) {
    std::vector<Vec3> xzx(static_cast<size_t>(skeleton.size()), Vec3::Zero());
    for (const char* name : {"upper_arm.L", "forearm.L", "hand.L"}) {
      const int b = skeleton.FindBone(name);
      for (int c = 0; c < 3; ++c) {
        xzx[static_cast<size_t>(b)][c] = std::uniform_real_distribution<double>(
            skeleton.bone(b).xzx_min[c], skeleton.bone(b).xzx_max[c])(rng);
      }
    }
    return xzx;
  };
  return r;
}

// ---------------------------------------------------------------------------------------------
// Solvers

enum class Solver { kSeed, kFast };

const char* SolverName(Solver solver) { return solver == Solver::kSeed ? "seed" : "fast"; }

ik::IkResult Solve(Solver solver, const BenchRig& r, const ik::IkProblem& problem) {
  if (solver == Solver::kSeed) {
    ik::SeedSolverOptions options;
    options.max_iterations = kSeedMaxIterations;
    options.tolerance = r.tolerance;
    return ik::SolveSeed(r.skeleton, problem, r.rest, options);
  }
  ik::FastSolverOptions options;
  options.tolerance = r.tolerance;
  return ik::SolveFast(r.skeleton, problem, r.rest, options);
}

// Largest distance of a handle tip from its target in the solved pose (rig units).
double WorstDistance(const BenchRig& r, const ik::IkProblem& problem, const ik::IkResult& result) {
  const std::vector<Vec3> tips = Tips(r.skeleton, result.xzx);
  double worst = 0;
  for (const ik::IkHandle& h : problem.handles) {
    worst = std::max(worst, (tips[static_cast<size_t>(h.bone)] - h.target).norm());
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------
// Per-solve statistics, timed outside Google Benchmark

struct SolveStats {
  std::vector<double> microseconds;         // one per target, wall time of the solve
  std::vector<double> iterations;           // one per target
  std::vector<double> error_in_tolerances;  // worst handle-tip distance / tolerance
  std::vector<bool> converged;              // error_in_tolerances ≤ 1
  int stop_counts[4] = {0, 0, 0, 0};        // indexed by ik::StopReason
};

SolveStats Measure(Solver solver, const BenchRig& r, int count) {
  SolveStats s;
  for (int t = 0; t < count; ++t) {
    const ik::IkProblem& problem = r.targets[static_cast<size_t>(t)];
    const auto start = std::chrono::steady_clock::now();
    const ik::IkResult result = Solve(solver, r, problem);
    const auto stop = std::chrono::steady_clock::now();
    s.microseconds.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    s.iterations.push_back(result.iterations);
    s.error_in_tolerances.push_back(WorstDistance(r, problem, result) / r.tolerance);
    s.converged.push_back(s.error_in_tolerances.back() <= 1.0);
    ++s.stop_counts[static_cast<int>(result.stop_reason)];
  }
  return s;
}

// Nearest-rank percentile p in (0, 1] of `values` (not empty).
double Percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

double Fraction(const std::vector<bool>& flags) {
  return flags.empty() ? 0
                       : static_cast<double>(std::count(flags.begin(), flags.end(), true)) /
                             static_cast<double>(flags.size());
}

void PrintHeader() {
  std::printf(
      "IK solves from the rest pose, one std::chrono::steady_clock reading around each solve.\n"
      "Converged: worst handle-tip distance <= tolerance = %g x rest size. Seed solver: "
      "max_iterations %d,\nonly the first %d targets of each set (seconds per solve on some "
      "rigs); fast solver: default options, all %d targets.\n"
      "Times in microseconds; p99 is nearest-rank (for N = %d it is the slowest solve).\n\n",
      kToleranceInRigSizes, kSeedMaxIterations, kSeedTableTargets, kTargets, kSeedTableTargets);
  std::printf("%-10s %-4s %4s %11s %11s %11s %8s %7s %7s %6s %9s %9s  %s\n", "rig", "solv", "N",
              "median_us", "p99_us", "mean_us", "mean_it", "med_it", "p99_it", "conv", "med_err",
              "max_err", "stops c/s/l/b");
}

void PrintRow(const BenchRig& r, Solver solver, const SolveStats& s) {
  std::printf(
      "%-10s %-4s %4zu %11.1f %11.1f %11.1f %8.1f %7.0f %7.0f %6.3f %9.3g %9.3g  %d/%d/%d/%d\n",
      r.name.c_str(), SolverName(solver), s.microseconds.size(), Percentile(s.microseconds, 0.5),
      Percentile(s.microseconds, 0.99), Mean(s.microseconds), Mean(s.iterations),
      Percentile(s.iterations, 0.5), Percentile(s.iterations, 0.99), Fraction(s.converged),
      Percentile(s.error_in_tolerances, 0.5), Percentile(s.error_in_tolerances, 1.0),
      s.stop_counts[static_cast<int>(ik::StopReason::kConverged)],
      s.stop_counts[static_cast<int>(ik::StopReason::kStalled)],
      s.stop_counts[static_cast<int>(ik::StopReason::kLimit)],
      s.stop_counts[static_cast<int>(ik::StopReason::kBudget)]);
  std::fflush(stdout);
}

// Seed time / fast time on the seed's targets: over all of them, and over those both solved to
// the tolerance (equal accuracy). Total time ratio and median of the per-target ratios.
std::string SpeedupLine(const BenchRig& r, const SolveStats& seed, const SolveStats& fast) {
  double seed_all = 0, fast_all = 0, seed_equal = 0, fast_equal = 0;
  std::vector<double> ratios_all, ratios_equal;
  for (size_t t = 0; t < seed.microseconds.size(); ++t) {
    const double ratio = seed.microseconds[t] / fast.microseconds[t];
    seed_all += seed.microseconds[t];
    fast_all += fast.microseconds[t];
    ratios_all.push_back(ratio);
    if (seed.converged[t] && fast.converged[t]) {
      seed_equal += seed.microseconds[t];
      fast_equal += fast.microseconds[t];
      ratios_equal.push_back(ratio);
    }
  }
  // Ratios are NaN where no target was solved to the tolerance by both.
  const double nan = std::nan("");
  char line[160];
  std::snprintf(line, sizeof(line), "%-10s %6zu/%-3zu %9.0f %9.0f %11.0f %11.0f", r.name.c_str(),
                ratios_equal.size(), ratios_all.size(),
                ratios_equal.empty() ? nan : seed_equal / fast_equal,
                ratios_equal.empty() ? nan : Percentile(ratios_equal, 0.5), seed_all / fast_all,
                Percentile(ratios_all, 0.5));
  return line;
}

void PrintTable(const std::vector<BenchRig>& rigs) {
  PrintHeader();
  std::vector<std::string> speedups;
  for (const BenchRig& r : rigs) {
    if (!r.error.empty()) {
      std::printf("%-10s skipped: %s\n", r.name.c_str(), r.error.c_str());
      continue;
    }
    // MARIONETTE_IK_BENCH_FAST_ONLY=1 leaves the (slow) seed rows out, for tuning the fast one.
    if (std::getenv("MARIONETTE_IK_BENCH_FAST_ONLY")) {
      PrintRow(r, Solver::kFast, Measure(Solver::kFast, r, static_cast<int>(r.targets.size())));
      continue;
    }
    const SolveStats seed = Measure(Solver::kSeed, r, kSeedTableTargets);
    PrintRow(r, Solver::kSeed, seed);
    const SolveStats fast = Measure(Solver::kFast, r, static_cast<int>(r.targets.size()));
    PrintRow(r, Solver::kFast, fast);
    speedups.push_back(SpeedupLine(r, seed, fast));
    if (r.name == "humanoid") {
      const double median = Percentile(fast.microseconds, 0.5);
      const double p99 = Percentile(fast.microseconds, 0.99);
      std::printf("%-10s fast target: median %.1f us (<= 100: %s), p99 %.1f us (<= 1000: %s)\n",
                  r.name.c_str(), median, median <= 100 ? "met" : "missed", p99,
                  p99 <= 1000 ? "met" : "missed");
    }
  }
  std::printf(
      "err: worst handle-tip distance / tolerance; stops: converged/stalled/limit/budget.\n\n"
      "Speed-up seed time / fast time on the seed's %d targets (target >= 50x at equal accuracy).\n"
      "both: targets both solvers converged on (equal accuracy); total: ratio of summed times;\n"
      "median: median of per-target ratios; all: every one of the seed's targets.\n"
      "%-10s %10s %9s %9s %11s %11s\n",
      kSeedTableTargets, "rig", "both", "total", "median", "all_total", "all_median");
  for (const std::string& line : speedups) std::printf("%s\n", line.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------------
// Dragging: what the editor does at 60 Hz. Each frame the handles' targets move along a smooth
// path (the tips of a pose blended from the rest pose to a random in-limit pose, then on to the
// next one, over 60 frames each), and the fast solver starts from the previous frame's answer
// with the editor's drag options: no restarts, at most ik::DragChangeCap per channel and frame,
// a 2 ms budget, pins held as at rest (where the drag began).
// 5 drags of 600 frames per rig; per-frame solve time, median and p99, and the fraction of frames
// that end within the tolerance (every target on the path is reachable); jump_deg: the largest
// change of a channel in a frame whose targets moved at most 1 % of the rig size.
struct DragStats {
  std::vector<double> micros, iterations;
  std::vector<bool> converged;
  int stop_counts[4] = {0, 0, 0, 0};  // indexed by ik::StopReason
  double jump = 0;  // largest change of a channel in a frame whose targets moved ≤ 1 % of the size
};

// The furthest a handle's target moved since the last frame (*last: their previous targets,
// updated; empty on the first frame).
double LargestMove(const ik::IkProblem& problem, std::vector<Vec3>* last) {
  double moved = 0;
  for (size_t k = 0; k < last->size() && k < problem.handles.size(); ++k) {
    moved = std::max(moved, (problem.handles[k].target - (*last)[k]).norm());
  }
  last->clear();
  for (const ik::IkHandle& h : problem.handles) last->push_back(h.target);
  return moved;
}

ik::FastSolverOptions DragOptions(double tolerance) {
  ik::FastSolverOptions options;
  options.tolerance = tolerance;
  options.max_restarts = 0;
  options.max_microseconds = 2000;
  return options;
}

// One frame's problem: `bones` pulled to their tips in `pose`, with the rig's chains and pins.
ik::IkProblem DragProblem(const BenchRig& r, const std::vector<Vec3>& pose) {
  const std::vector<Vec3> tips = Tips(r.skeleton, pose);
  ik::IkProblem problem;
  for (size_t k = 0; k < r.handle_bones.size(); ++k) {
    const int bone = r.handle_bones[k];
    const int chain = k < r.handle_chains.size() ? r.handle_chains[k] : 0;
    problem.handles.push_back({bone, tips[static_cast<size_t>(bone)], 1.0, chain});
  }
  problem.pins = r.pins;
  problem.pin_pose = r.rest;
  return problem;
}

// One drag of 600 frames along the path that `seed` draws, added to *stats.
void Drag(const BenchRig& r, unsigned seed, DragStats* out) {
  std::mt19937 rng(seed);
  const auto next_pose = [&r](std::mt19937& g) {
    return r.drag_pose ? r.drag_pose(g) : RandomPose(r.skeleton, g);
  };
  std::vector<Vec3> from = r.rest, to = next_pose(rng);
  std::vector<Vec3> pose = r.rest;  // the drag starts at rest, where the handles are
  DragStats& stats = *out;
  std::vector<Vec3> last_targets;
  for (int frame = 0; frame < 600; ++frame) {
    if (frame % 60 == 0 && frame > 0) {
      from = to;
      to = next_pose(rng);
    }
    const double s = (frame % 60 + 1) / 60.0;
    std::vector<Vec3> blend(from.size());
    for (size_t i = 0; i < from.size(); ++i) blend[i] = (1 - s) * from[i] + s * to[i];
    const ik::IkProblem problem = DragProblem(r, blend);
    const double moved = LargestMove(problem, &last_targets);
    ik::FastSolverOptions options = DragOptions(r.tolerance);
    options.max_change_degrees = ik::DragChangeCap(moved, r.skeleton.RestSize());
    const auto start = std::chrono::steady_clock::now();
    const ik::IkResult result = ik::SolveFast(r.skeleton, problem, pose, options);
    stats.micros.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    stats.iterations.push_back(result.iterations);
    stats.converged.push_back(result.stop_reason == ik::StopReason::kConverged);
    ++stats.stop_counts[static_cast<int>(result.stop_reason)];
    if (moved <= 0.01 * r.skeleton.RestSize()) {
      for (size_t b = 0; b < pose.size(); ++b) {
        stats.jump = std::max(stats.jump, (result.xzx[b] - pose[b]).cwiseAbs().maxCoeff());
      }
    }
    pose = result.xzx;
  }
}

// Five drags per rig, on five paths.
constexpr unsigned kDragSeeds[] = {77, 1, 2, 3, 4};

void PrintDragTable(const std::vector<BenchRig>& rigs) {
  std::printf(
      "Dragging from rest (warm start from the previous frame, the editor's drag options, 5 "
      "drags of 600 frames of 10 moves):\n");
  std::printf("%-18s %10s %10s %9s %8s %6s %8s  %s\n", "rig", "median_us", "p99_us", "mean_it",
              "p99_it", "conv", "jump_deg", "stops c/s/l/b");
  for (const BenchRig& r : rigs) {
    if (!r.error.empty()) continue;
    DragStats s;
    for (const unsigned seed : kDragSeeds) Drag(r, seed, &s);
    std::printf("%-18s %10.1f %10.1f %9.1f %8.0f %6.3f %8.2f  %d/%d/%d/%d\n", r.name.c_str(),
                Percentile(s.micros, 0.5), Percentile(s.micros, 0.99), Mean(s.iterations),
                Percentile(s.iterations, 0.99), Fraction(s.converged), s.jump, s.stop_counts[0],
                s.stop_counts[1], s.stop_counts[2], s.stop_counts[3]);
  }
  std::printf("\n");
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------------
// Google Benchmark: each iteration solves the next target of the rig's set; a run is a whole
// number of passes over the solver's targets. Counters: mean_iters (solver iterations per
// solve), converged (fraction of solves that stopped converged).

int BenchTargets(Solver solver, const BenchRig& r) {
  return solver == Solver::kSeed ? r.seed_bench_targets : static_cast<int>(r.targets.size());
}

void BM_Solve(benchmark::State& state, const BenchRig* r, Solver solver) {
  if (!r->error.empty()) {
    state.SkipWithError(r->error.c_str());
    return;
  }
  const int count = BenchTargets(solver, *r);
  int next = 0;
  double iterations = 0, converged = 0;
  for (auto _ : state) {
    const ik::IkResult result = Solve(solver, *r, r->targets[static_cast<size_t>(next)]);
    benchmark::DoNotOptimize(result.energy);
    iterations += result.iterations;
    converged += result.stop_reason == ik::StopReason::kConverged ? 1 : 0;
    next = (next + 1) % count;
  }
  state.counters["mean_iters"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["converged"] = benchmark::Counter(converged, benchmark::Counter::kAvgIterations);
}

void RegisterBenchmarks(const std::vector<BenchRig>& rigs) {
  for (Solver solver : {Solver::kSeed, Solver::kFast}) {
    for (const BenchRig& r : rigs) {
      const std::string name =
          std::string(solver == Solver::kSeed ? "BM_Seed/" : "BM_Fast/") + r.name;
      const int passes = solver == Solver::kSeed ? 1 : kFastBenchPasses;
      benchmark::RegisterBenchmark(name.c_str(), BM_Solve, &r, solver)
          ->Unit(benchmark::kMicrosecond)
          ->Iterations(std::max(1, passes * BenchTargets(solver, r)));
    }
  }
}

}  // namespace
}  // namespace marionette

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const std::vector<marionette::BenchRig> rigs = marionette::MakeRigs();
  marionette::PrintTable(rigs);
  std::vector<marionette::BenchRig> drag_rigs = rigs;
  drag_rigs.push_back(marionette::DefaultCharacterHand(false));
  drag_rigs.push_back(marionette::DefaultCharacterHand(true));
  marionette::PrintDragTable(drag_rigs);
  marionette::RegisterBenchmarks(rigs);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
