#include "teleop/ik/smallest_eigenvalue.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "teleop/ik/task_ldlt.hpp"

namespace teleop::ik {
namespace {

constexpr double kN = 6.0;
/// Stop once a step is below this fraction of the trace (which bounds every eigenvalue): the
/// next step would change nothing the rounding of A does not already blur.
constexpr double kRelativeStep = 4.0 * std::numeric_limits<double>::epsilon();
/// ... or below this fraction of the new shift while converging cubically (the step shrank by
/// more than kCubicShrink): the shift before it had this relative error, and the cubic
/// convergence leaves about its cube (1e-15) after it. Near a double root the iteration is only
/// linear (about 0.28 per step) until it is within the two roots' gap: no early stop there.
constexpr double kConvergedStep = 1e-5;
constexpr double kCubicShrink = 1e-3;
/// Simple roots need 2-4 steps; a double smallest root about 20 to full precision, and 16 leave
/// it within about 1e-11 [the matrix's unit].
constexpr int kMaxSteps = 16;

}  // namespace

double smallestEigenvalue(const Eigen::Matrix<double, 6, 6>& a) {
  TaskLdlt ldlt;
  if (!ldlt.compute(a, 0.0)) return 0.0;
  return smallestEigenvalue(a, ldlt, 0.0);
}

double smallestEigenvalue(const Eigen::Matrix<double, 6, 6>& a, TaskLdlt& ldlt, double shift) {
  const double scale = a.diagonal().sum();  // = sum of the eigenvalues >= the largest
  double previous_delta = std::numeric_limits<double>::infinity();
  for (int step = 0; step < kMaxSteps; ++step) {
    double g = 0.0, h = 0.0;
    ldlt.inverseTraces(g, h);
    const double spread = std::max(0.0, (kN - 1.0) * (kN * h - g * g));
    const double delta = kN / (g + std::sqrt(spread));
    if (!(delta > 0.0)) break;  // NaN or no progress
    const double next = shift + delta;
    // In exact arithmetic next <= lambda_min; a failed factorization means rounding put it on or
    // just past the root, which is then as close as this precision gets.
    const bool cubic = delta <= kCubicShrink * previous_delta;
    if (delta <= kRelativeStep * scale || (cubic && delta <= kConvergedStep * next) || !ldlt.compute(a, next))
      return std::max(next, 0.0);
    shift = next;
    previous_delta = delta;
  }
  return std::max(shift, 0.0);
}

}  // namespace teleop::ik
