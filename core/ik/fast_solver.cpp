#include "core/ik/fast_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/ik/ik_objective.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/tip_jacobian.h"

namespace marionette::ik {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
constexpr double kSingularBendDegrees = 1e-6;  // |θ2| below this counts as a straight joint
constexpr int kMaxRetries = 12;                // damping increases per iteration before stalling
constexpr double kStationary = 1e-12;          // relative decrease of E that counts as none
constexpr size_t kCrawlWindow = 3;             // steps over which progress is judged
constexpr double kCrawl = 1e-2;  // relative decrease over that window that is too slow

struct Channels {
  std::vector<bool> free;  // 3·#bones: not locked and affecting some residual tip
  Eigen::VectorXd lower, upper;
};

bool IsAncestorOrSelf(const rig::Skeleton& s, int ancestor, int bone) {
  for (int b = bone; b >= 0; b = s.bone(b).parent) {
    if (b == ancestor) return true;
  }
  return false;
}

Channels FreeChannels(const rig::Skeleton& s, const IkSetup& setup) {
  Channels channels{std::vector<bool>(static_cast<size_t>(3 * s.size()), false), setup.lower,
                    setup.upper};
  for (int i = 0; i < s.size(); ++i) {
    bool affects = false;
    for (int b : setup.bones) affects = affects || IsAncestorOrSelf(s, i, b);
    for (int c = 0; c < 3; ++c) {
      channels.free[static_cast<size_t>(3 * i + c)] =
          affects && setup.lower[3 * i + c] < setup.upper[3 * i + c];
    }
  }
  return channels;
}

double WorstDistance(const std::vector<Vec3>& tips, const IkSetup& setup) {
  double worst = 0;
  for (size_t k = 0; k < tips.size(); ++k) {
    worst = std::max(worst, (tips[k] - setup.targets[k]).norm());
  }
  return worst;
}

// The split φ of a straight joint's twist (θ3 = φ) whose bend plane lets θ2 reduce E fastest,
// the candidate φ + k·180° nearest the current θ3 that keeps θ1 and θ3 within their limits.
// Returns false when no candidate fits or the current split is already as good.
bool BestTwistSplit(const Channels& ch, int i, const Vec3& xzx, double g_y, double g_z,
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
bool IsStraightFreeJoint(const Channels& ch, const Eigen::VectorXd& theta, int i) {
  const size_t c = static_cast<size_t>(3 * i);
  return ch.free[c] && ch.free[c + 1] && ch.free[c + 2] &&
         std::abs(theta[3 * i + 1]) <= kSingularBendDegrees;
}

// Re-splits the twist of every straight joint (|θ2| ≈ 0, θ1 and θ3 free) toward the residual.
// `transforms` are the bone transforms at *theta.
void ResplitStraightJoints(const rig::Skeleton& s, const IkSetup& setup, const Channels& ch,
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

// Indices of channels that may move this iteration: free, and not pushed against a limit.
std::vector<Eigen::Index> MovableChannels(const Channels& ch, const Eigen::VectorXd& theta,
                                          const Eigen::VectorXd& gradient, bool* blocked) {
  std::vector<Eigen::Index> movable;
  *blocked = false;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    if (!ch.free[static_cast<size_t>(j)]) continue;
    const bool pushed_out = (theta[j] <= ch.lower[j] && gradient[j] > 0) ||
                            (theta[j] >= ch.upper[j] && gradient[j] < 0);
    if (pushed_out) {
      *blocked = *blocked || gradient[j] != 0;
      continue;
    }
    movable.push_back(j);
  }
  return movable;
}

// J Jᵀ over the given columns of J: a (3·#tips)² matrix.
Eigen::MatrixXd Gram(const Eigen::MatrixXd& j, const std::vector<Eigen::Index>& columns) {
  Eigen::MatrixXd selected(j.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t k = 0; k < columns.size(); ++k) {
    selected.col(static_cast<Eigen::Index>(k)) = j.col(columns[k]);
  }
  return selected * selected.transpose();
}

// The bound-respecting damped step (degrees, full length) for the `movable` channels, with
// gram = J Jᵀ over them: δ = −Jᵀ (J Jᵀ + λ² I)⁻¹ r. Channels the step would carry past a limit
// are moved exactly to it and taken out; the others are solved again for what is left of the
// residual (r + J δ_fixed), up to a few passes. The largest change is capped at max_step.
Eigen::VectorXd DampedStep(const Eigen::MatrixXd& j, const Eigen::VectorXd& r,
                           std::vector<Eigen::Index> movable, Eigen::MatrixXd gram, double lambda2,
                           const Eigen::VectorXd& theta, const Channels& ch, double max_step) {
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(theta.size());
  Eigen::VectorXd residual = r;
  for (int pass = 0; pass < 4 && !movable.empty(); ++pass) {
    Eigen::MatrixXd a = gram;
    a.diagonal().array() += lambda2;
    const Eigen::VectorXd y = a.llt().solve(residual);  // SPD: λ² > 0
    std::vector<Eigen::Index> still;
    for (Eigen::Index c : movable) {
      const double moved = theta[c] - j.col(c).dot(y) * kDegreesPerRadian;
      const double bounded = std::clamp(moved, ch.lower[c], ch.upper[c]);
      delta[c] = bounded - theta[c];
      if (bounded == moved) {
        still.push_back(c);
      } else {  // fixed at its limit from now on
        residual += j.col(c) * (delta[c] / kDegreesPerRadian);
        gram.noalias() -= j.col(c) * j.col(c).transpose();
      }
    }
    if (still.size() == movable.size() || pass == 3) break;
    for (Eigen::Index c : still) delta[c] = 0;
    movable = std::move(still);
  }
  const double largest = delta.cwiseAbs().maxCoeff();
  if (largest > max_step) delta *= max_step / largest;
  return delta;
}

// Weighted residual r = W^½ (x − q) (3·#residuals) and the matching rows of J in radians.
void WeightedSystem(const IkSetup& setup, const std::vector<Vec3>& tips, Eigen::MatrixXd* j,
                    Eigen::VectorXd* r) {
  r->resize(3 * static_cast<Eigen::Index>(tips.size()));
  for (size_t k = 0; k < tips.size(); ++k) {
    const double w = std::sqrt(setup.weights[k]);
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(k);
    r->segment<3>(row) = w * (tips[k] - setup.targets[k]);
    j->middleRows<3>(row) *= w * kDegreesPerRadian;
  }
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
  const Channels& channels;
  const FastSolverOptions& options;
  const Budget& budget;
  double tolerance;
  double size;  // the skeleton's rest size
};

struct Descent {
  Eigen::VectorXd theta;
  AffineList transforms;  // bone transforms at theta
  std::vector<Vec3> tips;
  double energy = 0;
  int iterations = 0;
  StopReason reason = StopReason::kBudget;
};

// One damped step from d->theta; false when no step decreases E. *stationary: the decrease was
// negligible. *blocked: some channel is held at a limit.
bool TryStep(const Context& c, double* lambda2, Descent* d, bool* stationary, bool* blocked) {
  ResplitStraightJoints(c.skeleton, c.setup, c.channels, d->tips, d->transforms, &d->theta);
  Eigen::MatrixXd j = c.objective.JacobianFrom(d->theta, d->transforms);
  Eigen::VectorXd r;
  WeightedSystem(c.setup, d->tips, &j, &r);
  const Eigen::VectorXd gradient = j.transpose() * r;
  const std::vector<Eigen::Index> movable =
      MovableChannels(c.channels, d->theta, gradient, blocked);
  const double size2 = c.size * c.size;
  const Eigen::MatrixXd gram = Gram(j, movable);
  for (int retry = 0; retry < kMaxRetries && !movable.empty(); ++retry) {
    const Eigen::VectorXd candidate =
        (d->theta + DampedStep(j, r, movable, gram, *lambda2, d->theta, c.channels,
                               c.options.max_step_degrees))
            .cwiseMax(c.setup.lower)
            .cwiseMin(c.setup.upper);
    std::vector<Vec3> tips = c.objective.ResidualTips(candidate);
    const double energy = c.objective.EnergyOfTips(tips);
    if (energy < d->energy) {  // false for NaN too
      *stationary = d->energy - energy <= kStationary * d->energy;
      d->theta = candidate;
      d->transforms = c.objective.last_transforms();
      d->tips = std::move(tips);
      d->energy = energy;
      *lambda2 = std::max(*lambda2 / 9.0, 1e-12 * size2);
      return true;
    }
    *lambda2 *= 16.0;
  }
  return false;
}

// True when E fell by less than kCrawl (relative) over the last kCrawlWindow accepted steps: a
// local minimum that the damping only creeps along (restarts do better). *recent: E history.
bool Crawling(double energy, std::vector<double>* recent) {
  recent->push_back(energy);
  if (recent->size() <= kCrawlWindow) return false;
  const double before = (*recent)[recent->size() - 1 - kCrawlWindow];
  return energy > (1.0 - kCrawl) * before;
}

// Damped least squares from theta until converged, stationary or out of budget.
Descent Descend(const Context& c, Eigen::VectorXd theta, int max_iterations) {
  Descent d;
  d.theta = theta.cwiseMax(c.setup.lower).cwiseMin(c.setup.upper);
  d.tips = c.objective.ResidualTips(d.theta);
  d.transforms = c.objective.last_transforms();
  d.energy = c.objective.EnergyOfTips(d.tips);
  double lambda2 = 1e-6 * c.size * c.size;
  std::vector<double> recent;
  while (d.iterations < max_iterations && !c.budget.Exceeded()) {
    if (WorstDistance(d.tips, c.setup) <= c.tolerance) {
      d.reason = StopReason::kConverged;
      return d;
    }
    ++d.iterations;
    bool stationary = false, blocked = false;
    if (!TryStep(c, &lambda2, &d, &stationary, &blocked) || stationary ||
        Crawling(d.energy, &recent)) {
      d.reason = blocked ? StopReason::kLimit : StopReason::kStalled;
      return d;
    }
  }
  if (WorstDistance(d.tips, c.setup) <= c.tolerance) d.reason = StopReason::kConverged;
  return d;
}

// The k-th restart pose. k = 0: the given (stuck) pose with every free channel that sits on a limit
// moved 15% into its range (straight knees and elbows at their stop get a slight bend, the usual
// way out of such a minimum). k ≥ 1: free channels spread over their limits (capped to ±180°) by a
// golden-ratio sequence, so restarts are deterministic and cover the range.
Eigen::VectorXd RestartPose(const Channels& ch, const Eigen::VectorXd& start, int k) {
  Eigen::VectorXd pose = start;
  for (Eigen::Index j = 0; j < pose.size(); ++j) {
    if (!ch.free[static_cast<size_t>(j)]) continue;
    const double lo = std::max(ch.lower[j], -180.0), hi = std::min(ch.upper[j], 180.0);
    if (k == 0) {
      const double inset = std::min(0.15 * (hi - lo), 30.0);
      if (pose[j] <= ch.lower[j]) pose[j] = ch.lower[j] + inset;
      if (pose[j] >= ch.upper[j]) pose[j] = ch.upper[j] - inset;
      continue;
    }
    const double u = std::fmod(0.5 + (k * pose.size() + j + 1) * 0.6180339887498949, 1.0);
    pose[j] = lo + u * (hi - lo);
  }
  return pose;
}

}  // namespace

IkResult SolveFast(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const FastSolverOptions& options) {
  const Budget budget(options.max_microseconds);
  const IkSetup setup = ResolveIkProblem(skeleton, problem, start);
  const IkObjective objective(skeleton, setup);
  const Channels channels = FreeChannels(skeleton, setup);
  const double tolerance = options.tolerance >= 0 ? options.tolerance : 1e-6 * skeleton.RestSize();
  const Context context{skeleton, setup,  objective, channels,
                        options,  budget, tolerance, skeleton.RestSize()};
  const Eigen::VectorXd start_theta =
      FlattenAngles(start).cwiseMax(setup.lower).cwiseMin(setup.upper);
  // A joint exactly on its stop is a poor start for a gradient method (a straight knee cannot
  // tell which way to bend); when restarts are allowed (not during a drag), start with such
  // channels moved slightly inside their range, as restart 0 would.
  Descent best = Descend(
      context, options.max_restarts > 0 ? RestartPose(channels, start_theta, 0) : start_theta,
      options.max_iterations);
  int iterations = best.iterations;
  for (int k = 0; k < options.max_restarts && !budget.Exceeded() &&
                  (best.reason == StopReason::kStalled || best.reason == StopReason::kLimit);
       ++k) {
    // Restart 0 frees the stuck pose from its limits; the others start afresh.
    const Eigen::VectorXd& from = k == 0 ? best.theta : start_theta;
    Descent again = Descend(context, RestartPose(channels, from, k), options.max_iterations);
    iterations += again.iterations;
    if (again.energy < best.energy) best = std::move(again);
  }
  IkResult result;
  result.xzx = UnflattenAngles(best.theta);
  result.energy = best.energy;
  result.iterations = iterations;
  result.stop_reason = best.reason;
  result.seconds = budget.ElapsedSeconds();
  return result;
}

}  // namespace marionette::ik
