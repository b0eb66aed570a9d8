#include "core/ik/fast_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/base/angles.h"
#include "core/ik/held_rotations.h"
#include "core/ik/ik_objective.h"
#include "core/ik/solver_channels.h"
#include "core/ik/straight_hinges.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/tip_jacobian.h"

namespace marionette::ik {
namespace {

constexpr double kSingularBendDegrees = 1e-6;  // |θ2| below this counts as a straight joint
constexpr int kMaxRetries = 12;                // damping increases per iteration before stalling
constexpr double kStationary = 1e-12;          // relative decrease of E that counts as none
constexpr size_t kCrawlWindow = 3;             // steps over which progress is judged
constexpr double kCrawl = 1e-2;                // relative decrease over that window: too slow
constexpr double kSettledDegrees = 1e-3;       // a settle step this small ends the solve

// The split φ of a straight joint's twist (θ3 = φ) whose bend plane lets θ2 reduce E fastest,
// the candidate φ + k·180° nearest the current θ3 that keeps θ1 and θ3 within their limits.
// Returns false when no candidate fits or the current split is already as good.
bool BestTwistSplit(const SolverChannels& ch, int i, const Vec3& xzx, double g_y, double g_z,
                    double* phi) {
  const double best = std::atan2(-g_y, g_z) * kDegreesPerRadian;
  const double sum = xzx.x() + xzx.z();
  const double magnitude = std::hypot(g_y, g_z);
  const double current = std::abs(std::cos(xzx.z() / kDegreesPerRadian) * g_z -
                                  std::sin(xzx.z() / kDegreesPerRadian) * g_y);
  if (magnitude == 0 || current >= 0.999 * magnitude) return false;
  bool found = false;
  const double k0 = std::round((xzx.z() - best) / 180.0);
  for (double dk : {0.0, -1.0, 1.0, -2.0, 2.0}) {
    const double candidate = best + (k0 + dk) * 180.0;
    const double theta1 = sum - candidate;
    const bool fits = candidate >= ch.lower[3 * i + 2] && candidate <= ch.upper[3 * i + 2] &&
                      theta1 >= ch.lower[3 * i] && theta1 <= ch.upper[3 * i];
    if (fits && (!found || std::abs(candidate - xzx.z()) < std::abs(*phi - xzx.z()))) {
      *phi = candidate;
      found = true;
    }
  }
  return found;
}

// True when bone i is straight (|θ2| ≈ 0) with all three channels free.
bool IsStraightFreeJoint(const SolverChannels& ch, const Eigen::VectorXd& theta, int i) {
  const size_t c = static_cast<size_t>(3 * i);
  return ch.free[c] && ch.free[c + 1] && ch.free[c + 2] &&
         std::abs(theta[3 * i + 1]) <= kSingularBendDegrees;
}

// Re-splits the twist of every straight joint (|θ2| ≈ 0, θ1 and θ3 free) toward the residual.
// `transforms` are the bone transforms at *theta.
void ResplitStraightJoints(const rig::Skeleton& s, const IkSetup& setup, const SolverChannels& ch,
                           const std::vector<Vec3>& tips, const AffineList& transforms,
                           Eigen::VectorXd* theta) {
  const std::vector<Vec3> xzx = UnflattenAngles(*theta);
  for (int i = 0; i < s.size(); ++i) {
    if (!IsStraightFreeJoint(ch, *theta, i)) continue;
    const Affine frame = kinematics::ChannelFrame(s, xzx, transforms, i);
    double g_y = 0, g_z = 0;  // dE/dθ2 (up to 2·π/180) for bend planes Rx(0) and Rx(−90°)
    for (size_t k = 0; k < tips.size(); ++k) {
      if (!IsAncestorOrSelf(s, i, setup.bones[k])) continue;
      const Vec3 arm = tips[k] - frame.translation();
      const Vec3 r = setup.weights[k] * (tips[k] - setup.targets[k]);
      g_y += r.dot(frame.linear().col(1).cross(arm));
      g_z += r.dot(frame.linear().col(2).cross(arm));
    }
    double phi = 0;
    if (!BestTwistSplit(ch, i, xzx[static_cast<size_t>(i)], g_y, g_z, &phi)) continue;
    (*theta)[3 * i] = xzx[static_cast<size_t>(i)].x() + xzx[static_cast<size_t>(i)].z() - phi;
    (*theta)[3 * i + 2] = phi;
  }
}

// J Jᵀ over the given columns of J: a (#rows)² matrix.
Eigen::MatrixXd Gram(const Eigen::MatrixXd& j, const std::vector<Eigen::Index>& columns) {
  Eigen::MatrixXd selected(j.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t k = 0; k < columns.size(); ++k) {
    selected.col(static_cast<Eigen::Index>(k)) = j.col(columns[k]);
  }
  return selected * selected.transpose();
}

// The bound-respecting damped step (degrees, full length) for the `movable` channels, with
// j = J̃ = J M (per radian) and gram = J̃ J̃ᵀ over them: δ = −M J̃ᵀ (J̃ J̃ᵀ + λ² I)⁻¹ r. SolverChannels
// the step would carry past a limit are moved exactly to it and taken out; the others are solved
// again for what is left of the residual (r + J δ_fixed), up to a few passes.
Eigen::VectorXd DampedStep(const Eigen::MatrixXd& j, const Eigen::VectorXd& r,
                           std::vector<Eigen::Index> movable, Eigen::MatrixXd gram, double lambda2,
                           const Eigen::VectorXd& theta, const SolverChannels& ch) {
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(theta.size());
  Eigen::VectorXd residual = r;
  for (int pass = 0; pass < 4 && !movable.empty(); ++pass) {
    Eigen::MatrixXd a = gram;
    a.diagonal().array() += lambda2;
    const Eigen::VectorXd y = a.llt().solve(residual);  // SPD: λ² > 0
    std::vector<Eigen::Index> still;
    for (Eigen::Index c : movable) {
      const double m = ch.mobility[c];
      const double moved = theta[c] - m * j.col(c).dot(y) * kDegreesPerRadian;
      const double bounded = std::clamp(moved, ch.lower[c], ch.upper[c]);
      delta[c] = bounded - theta[c];
      if (bounded == moved) {
        still.push_back(c);
      } else {  // fixed at its limit from now on
        residual += j.col(c) * (delta[c] / (m * kDegreesPerRadian));
        gram.noalias() -= j.col(c) * j.col(c).transpose();
      }
    }
    if (still.size() == movable.size() || pass == 3) break;
    for (Eigen::Index c : still) delta[c] = 0;
    movable = std::move(still);
  }
  return delta;
}

// The least-change step (degrees): β of the way from θ back to the reference in the stiffness
// metric, projected onto what leaves the residual unchanged to first order: M P z̃ with
// z̃ = −β M⁻¹ (θ − θ_ref) (radians) over the movable channels.
Eigen::VectorXd NullStep(const Eigen::MatrixXd& j, const std::vector<Eigen::Index>& movable,
                         const Eigen::LLT<Eigen::MatrixXd>& damped_gram,
                         const Eigen::VectorXd& theta, const Eigen::VectorXd& reference,
                         const SolverChannels& ch, double rate) {
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(theta.size());
  if (rate <= 0 || movable.empty()) return delta;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(theta.size());
  Eigen::VectorXd jz = Eigen::VectorXd::Zero(j.rows());
  for (Eigen::Index c : movable) {
    z[c] = -rate * (theta[c] - reference[c]) / (ch.mobility[c] * kDegreesPerRadian);
    jz += j.col(c) * z[c];
  }
  if (z.cwiseAbs().maxCoeff() == 0) return delta;
  const Eigen::VectorXd u = damped_gram.solve(jz);
  for (Eigen::Index c : movable) {
    delta[c] = ch.mobility[c] * (z[c] - j.col(c).dot(u)) * kDegreesPerRadian;
  }
  return delta;
}

// Scales δ so that no channel moves more than max_step degrees.
Eigen::VectorXd Capped(Eigen::VectorXd delta, double max_step) {
  const double largest = delta.size() == 0 ? 0.0 : delta.cwiseAbs().maxCoeff();
  if (largest > max_step) delta *= max_step / largest;
  return delta;
}

class Budget {
 public:
  explicit Budget(double microseconds) : limit_(microseconds) {}
  bool Exceeded() const { return limit_ > 0 && ElapsedSeconds() * 1e6 >= limit_; }
  double ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double limit_;
};

// Everything one descent needs, fixed for the whole solve.
struct Context {
  const rig::Skeleton& skeleton;
  const IkSetup& setup;
  const IkObjective& objective;
  const SolverChannels& channels;
  const FastSolverOptions& options;
  const Budget& budget;
  double tolerance;
  double size;  // the skeleton's rest size
};

// A pose and what the solve needs of it.
struct State {
  Eigen::VectorXd theta;
  AffineList transforms;  // bone transforms at theta
  std::vector<Vec3> tips;
  Eigen::VectorXd held;  // held rotations' residual
  double energy = 0;
};

State Evaluate(const Context& c, const Eigen::VectorXd& theta) {
  State s;
  s.theta = theta;
  s.tips = c.objective.ResidualTips(theta);
  s.transforms = c.objective.last_transforms();
  s.held = HeldRotationResiduals(c.skeleton, c.setup, s.transforms);
  s.energy = c.objective.EnergyOfTips(s.tips) + s.held.squaredNorm();
  return s;
}

// The largest tip distance or held-rotation residual (rig units).
double WorstDistance(const Context& c, const State& s) {
  double worst = 0;
  for (size_t k = 0; k < s.tips.size(); ++k) {
    worst = std::max(worst, (s.tips[k] - c.setup.targets[k]).norm());
  }
  for (Eigen::Index k = 0; k < s.held.size() / 3; ++k) {
    worst = std::max(worst, s.held.segment<3>(3 * k).norm());
  }
  return worst;
}

// Σ ((θ − θ_ref) / m)² over the free channels: the change that least change minimises.
double ChangeFromReference(const Context& c, const Eigen::VectorXd& theta) {
  double sum = 0;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    if (!c.channels.free[static_cast<size_t>(j)]) continue;
    sum += std::pow((theta[j] - c.setup.reference[j]) / c.channels.mobility[j], 2);
  }
  return sum;
}

// The residual r (tips W^½ (x − q), then held rotations) and J̃ = J M per radian.
void WeightedSystem(const Context& c, const State& s, Eigen::MatrixXd* j, Eigen::VectorXd* r) {
  const Eigen::Index tip_rows = 3 * static_cast<Eigen::Index>(s.tips.size());
  const Eigen::MatrixXd tips = c.objective.JacobianFrom(s.theta, s.transforms);
  j->resize(tip_rows + s.held.size(), s.theta.size());
  r->resize(tip_rows + s.held.size());
  j->topRows(tip_rows) = tips;
  for (size_t k = 0; k < s.tips.size(); ++k) {
    const double w = std::sqrt(c.setup.weights[k]);
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(k);
    r->segment<3>(row) = w * (s.tips[k] - c.setup.targets[k]);
    j->middleRows<3>(row) *= w;
  }
  if (s.held.size() > 0) {
    j->bottomRows(s.held.size()) =
        HeldRotationJacobian(c.skeleton, c.setup, UnflattenAngles(s.theta), s.transforms);
    r->tail(s.held.size()) = s.held;
  }
  *j *= kDegreesPerRadian;
  for (Eigen::Index col = 0; col < j->cols(); ++col) j->col(col) *= c.channels.mobility[col];
}

// The task and least-change steps at s with damping λ² (degrees each).
struct Steps {
  Eigen::VectorXd task, null;
};

struct Linearised {
  Eigen::MatrixXd j;
  Eigen::VectorXd r;
  std::vector<Eigen::Index> movable;
  Eigen::MatrixXd gram;
  bool blocked = false;
};

Linearised Linearise(const Context& c, const State& s) {
  Linearised l;
  WeightedSystem(c, s, &l.j, &l.r);
  const Eigen::VectorXd gradient = l.j.transpose() * l.r;
  l.movable = MovableChannels(c.channels, s.theta, gradient, &l.blocked);
  l.gram = Gram(l.j, l.movable);
  return l;
}

// The task step at s with damping λ², and with `least_change` the null-space step too.
Steps StepsAt(const Context& c, const Linearised& l, const State& s, double lambda2,
              bool least_change) {
  Steps steps{DampedStep(l.j, l.r, l.movable, l.gram, lambda2, s.theta, c.channels),
              Eigen::VectorXd::Zero(s.theta.size())};
  if (least_change) {
    Eigen::MatrixXd a = l.gram;
    a.diagonal().array() += lambda2;
    steps.null = NullStep(l.j, l.movable, Eigen::LLT<Eigen::MatrixXd>(a), s.theta,
                          c.setup.reference, c.channels, c.options.least_change_rate);
  }
  return steps;
}

Eigen::VectorXd Clamped(const Context& c, const Eigen::VectorXd& theta) {
  return theta.cwiseMax(c.channels.lower).cwiseMin(c.channels.upper);
}

// One damped step from *s (straight joints' twists re-split first), retrying with more damping;
// false when no step decreases E, with *s unchanged: a re-split is the same rotation only to
// rounding (and to |θ2| ≤ kSingularBendDegrees), so it must not keep the energy of *s.
// *stationary: the decrease was negligible. *blocked: some channel is held at a limit.
bool TryStep(const Context& c, double* lambda2, State* s, bool* stationary, bool* blocked) {
  State split = *s;
  ResplitStraightJoints(c.skeleton, c.setup, c.channels, s->tips, s->transforms, &split.theta);
  const Linearised l = Linearise(c, split);
  *blocked = l.blocked;
  for (int retry = 0; retry < kMaxRetries && !l.movable.empty(); ++retry) {
    const Steps steps = StepsAt(c, l, split, *lambda2, false);
    State next =
        Evaluate(c, Clamped(c, split.theta + Capped(steps.task, c.options.max_step_degrees)));
    if (next.energy < s->energy) {  // false for NaN too
      *stationary = s->energy - next.energy <= kStationary * s->energy;
      *s = std::move(next);
      *lambda2 = std::max(*lambda2 / 9.0, 1e-12 * c.size * c.size);
      return true;
    }
    *lambda2 *= 16.0;
  }
  return false;
}

// After convergence: least-change steps that keep every residual within the tolerance, until
// they no longer move the pose or the settle budget is spent.
void Settle(const Context& c, double lambda2, State* s, int* iterations) {
  for (int k = 0; k < c.options.max_settle_iterations && c.options.least_change_rate > 0 &&
                  !c.budget.Exceeded();
       ++k) {
    const Linearised l = Linearise(c, *s);
    if (l.movable.empty()) return;
    const Steps steps = StepsAt(c, l, *s, lambda2, true);
    const Eigen::VectorXd delta = Capped(steps.task + steps.null, c.options.max_step_degrees);
    if (delta.cwiseAbs().maxCoeff() < kSettledDegrees) return;
    ++*iterations;
    State next = Evaluate(c, Clamped(c, s->theta + delta));
    if (WorstDistance(c, next) > c.tolerance ||
        ChangeFromReference(c, next.theta) >= ChangeFromReference(c, s->theta)) {
      return;
    }
    *s = std::move(next);
  }
}

// True when E fell by less than kCrawl (relative) over the last kCrawlWindow accepted steps: a
// local minimum that the damping only creeps along (restarts do better). *recent: E history.
bool Crawling(double energy, std::vector<double>* recent) {
  recent->push_back(energy);
  if (recent->size() <= kCrawlWindow) return false;
  const double before = (*recent)[recent->size() - 1 - kCrawlWindow];
  return energy > (1.0 - kCrawl) * before;
}

struct Descent {
  State state;
  int iterations = 0;
  StopReason reason = StopReason::kBudget;
};

// Damped least squares from theta until converged, stationary or out of budget.
Descent Descend(const Context& c, const Eigen::VectorXd& theta, int max_iterations) {
  Descent d;
  d.state = Evaluate(c, Clamped(c, theta));
  double lambda2 = 1e-6 * c.size * c.size;
  std::vector<double> recent;
  while (d.iterations < max_iterations && !c.budget.Exceeded()) {
    if (WorstDistance(c, d.state) <= c.tolerance) {
      Settle(c, lambda2, &d.state, &d.iterations);
      d.reason = StopReason::kConverged;
      return d;
    }
    ++d.iterations;
    bool stationary = false, blocked = false;
    if (!TryStep(c, &lambda2, &d.state, &stationary, &blocked) || stationary ||
        Crawling(d.state.energy, &recent)) {
      d.reason = blocked ? StopReason::kLimit : StopReason::kStalled;
      return d;
    }
  }
  if (WorstDistance(c, d.state) <= c.tolerance) d.reason = StopReason::kConverged;
  return d;
}

// The first descent's start: the warm start with straight hinges folded toward their targets
// (straight_hinges.h), and the channels whose folds the solve keeps (their bounds tightened).
Eigen::VectorXd FoldedStart(const rig::Skeleton& skeleton, const IkSetup& setup,
                            const Eigen::VectorXd& start, SolverChannels* channels) {
  const AffineList transforms = kinematics::PosedTransforms(skeleton, UnflattenAngles(start));
  const HingeFolds folds =
      FoldStraightHinges(skeleton, setup, channels->lower, channels->upper, start, transforms);
  for (const auto& [c, direction] : folds.held) {
    if (direction > 0) channels->lower[c] = std::max(channels->lower[c], folds.theta[c]);
    if (direction < 0) channels->upper[c] = std::min(channels->upper[c], folds.theta[c]);
  }
  return folds.theta;
}

IkResult ResultOf(const Context& c, const Descent& best, int iterations) {
  IkResult result;
  result.xzx = UnflattenAngles(best.state.theta);
  result.energy = best.state.energy;
  result.residual = WorstDistance(c, best.state);
  result.iterations = iterations;
  result.stop_reason = best.reason;
  result.seconds = c.budget.ElapsedSeconds();
  return result;
}

// Whether some residual tip's target lies beyond the farthest its bone's tip can get: from the
// tail of its topmost ancestor that can move (posed space; nothing above it moves, so it stays
// put), at most the sum of the rigid offsets down the chain (rest-space tail-to-tail distances,
// which rotations keep) plus the bone's length. No pose reaches such a target.
bool SomeTargetOutOfReach(const rig::Skeleton& s, const IkSetup& setup,
                          const AffineList& transforms) {
  for (size_t k = 0; k < setup.bones.size(); ++k) {
    int top = -1;
    double reach = s.bone(setup.bones[k]).length;
    for (int b = setup.bones[k]; b >= 0; b = s.bone(b).parent) {
      if ((setup.lower.segment<3>(3 * b).array() < setup.upper.segment<3>(3 * b).array()).any()) {
        top = b;
      }
    }
    if (top < 0) continue;
    for (int b = setup.bones[k]; b != top; b = s.bone(b).parent) {
      const int parent = s.bone(b).parent;
      reach += (s.bone(b).rest_T.translation() - s.bone(parent).rest_T.translation()).norm();
    }
    const Vec3 pivot = transforms[static_cast<size_t>(top)] * s.bone(top).rest_T.translation();
    if ((setup.targets[k] - pivot).norm() > reach * (1 + 1e-9)) return true;
  }
  return false;
}

// A capped solve that ended short: the same problem solved without the cap, with restarts, from
// `start`. When that reaches the targets, the step straight toward it (every channel scaled
// alike) that changes no channel by more than the cap; otherwise none. The step may raise the
// residual for a few calls: it leaves the basin that held the solve short.
// *iterations: the search's, added whether or not it reached.
std::optional<Descent> TowardReachingPose(const Context& c, const IkProblem& problem,
                                          const Eigen::VectorXd& start, int* iterations) {
  // Any pose's transforms serve: the pivots depend only on bones that do not move.
  if (SomeTargetOutOfReach(c.skeleton, c.setup, c.objective.last_transforms())) return std::nullopt;
  FastSolverOptions search = c.options;
  search.max_change_degrees = 0;
  search.max_restarts = c.options.reach_search_restarts;
  if (c.options.max_microseconds > 0) {
    search.max_microseconds =
        std::max(1.0, c.options.max_microseconds - c.budget.ElapsedSeconds() * 1e6);
  }
  const IkResult reaching = SolveFast(c.skeleton, problem, UnflattenAngles(start), search);
  *iterations += reaching.iterations;
  if (reaching.stop_reason != StopReason::kConverged) return std::nullopt;
  const Eigen::VectorXd step = FlattenAngles(reaching.xzx) - start;
  const double largest = step.cwiseAbs().maxCoeff();
  const double scale =
      largest > c.options.max_change_degrees ? c.options.max_change_degrees / largest : 1.0;
  Descent d;
  d.state = Evaluate(c, Clamped(c, start + scale * step));
  d.reason =
      WorstDistance(c, d.state) <= c.tolerance ? StopReason::kConverged : StopReason::kBudget;
  return d;
}

// A solve that ends short of the targets returns the start when it found nothing lower: the
// folds of FoldedStart may raise E, and the descent from them is monotone only from there.
Descent NoWorseThanStart(const Context& c, const Eigen::VectorXd& start, Descent best) {
  if (best.reason == StopReason::kConverged) return best;
  State at_start = Evaluate(c, start);
  if (best.state.energy <= at_start.energy) return best;  // false for NaN too
  best.state = std::move(at_start);
  if (WorstDistance(c, best.state) <= c.tolerance) best.reason = StopReason::kConverged;
  return best;
}

}  // namespace

IkResult SolveFast(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const FastSolverOptions& options) {
  const Budget budget(options.max_microseconds);
  const IkSetup setup = ResolveIkProblem(skeleton, problem, start);
  const IkObjective objective(skeleton, setup);
  const Eigen::VectorXd start_theta =
      FlattenAngles(start).cwiseMax(setup.lower).cwiseMin(setup.upper);
  const SolverChannels all = FreeChannels(skeleton, setup, start_theta, options.max_change_degrees);
  SolverChannels held = all;  // with the folded hinges kept folded
  Eigen::VectorXd from = FoldedStart(skeleton, setup, start_theta, &held);
  const double tolerance = options.tolerance >= 0 ? options.tolerance : 1e-6 * skeleton.RestSize();
  const double size = skeleton.RestSize();
  Descent best;
  int iterations = 0;
  for (const double level : StiffnessLevels(all)) {
    const SolverChannels stage = UpToStiffness(held, level);
    const Context context{skeleton, setup, objective, stage, options, budget, tolerance, size};
    best = Descend(context, from, options.max_iterations);
    iterations += best.iterations;
    from = best.state.theta;
    if (best.reason == StopReason::kConverged || budget.Exceeded()) break;
    if (AtChangeBound(stage, all, setup, best.state.theta)) {
      best.reason = StopReason::kBudget;  // not a reason to move stiffer channels
      break;
    }
  }
  const Context context{skeleton, setup, objective, all, options, budget, tolerance, size};
  if (options.max_change_degrees > 0 && options.reach_search_restarts > 0 &&
      best.reason != StopReason::kConverged && !budget.Exceeded()) {
    // Kept even where it raises E: the slide leaves a basin that cannot reach.
    std::optional<Descent> toward = TowardReachingPose(context, problem, start_theta, &iterations);
    if (toward) return ResultOf(context, *toward, iterations);
  }
  for (int k = 0; k < options.max_restarts && !budget.Exceeded() &&
                  (best.reason == StopReason::kStalled || best.reason == StopReason::kLimit);
       ++k) {
    // Restart 0 frees the stuck pose from its limits; the others start afresh.
    const Eigen::VectorXd& restart_from = k == 0 ? best.state.theta : start_theta;
    Descent again = Descend(context, RestartPose(all, restart_from, k), options.max_iterations);
    iterations += again.iterations;
    if (again.state.energy < best.state.energy) best = std::move(again);
  }
  return ResultOf(context, NoWorseThanStart(context, start_theta, std::move(best)), iterations);
}

}  // namespace marionette::ik
