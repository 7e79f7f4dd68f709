// The WAM's printed orientation entries (end of section 3.1 of the seed) against the product of
// Table 3.1's matrices (eq 3.1), on random joints: n1, s1, a1, a2 and n3 are right as printed;
// n2, s2, s3 and a3 are not, and their corrected forms (docs/kinematics.md) are exact.
// Joint variables theta1..theta7 with Table 3.1's offsets (theta4 - pi/2, theta5 - pi/2) already
// expanded, as in the printed T_4^3 and T_5^4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "test_robots.hpp"

namespace teleop::kin {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1e-12;

struct Trig {
  double c1, c2, c3, c4, c5, c6, c7, s1, s2, s3, s4, s5, s6, s7;
  explicit Trig(const JointVector& q)
      : c1(std::cos(q[0])), c2(std::cos(q[1])), c3(std::cos(q[2])), c4(std::cos(q[3])), c5(std::cos(q[4])),
        c6(std::cos(q[5])), c7(std::cos(q[6])), s1(std::sin(q[0])), s2(std::sin(q[1])), s3(std::sin(q[2])),
        s4(std::sin(q[3])), s5(std::sin(q[4])), s6(std::sin(q[5])), s7(std::sin(q[6])) {}
};

// Every entry of row r has the same structure in the arm terms A_r, B_r, C_r (row 1: A = c1c2c3 -
// s1s3, B = c1s2, C = c1c2s3 + s1c3; row 2: s1c2c3 + c1s3, s1s2, s1c2s3 - c1c3; row 3: -s2c3,
// c2, -s2s3), which is how the printed row 1 and n3 read:
//   n = (((A s4 + B c4) s5 - C c5) c6 + (A c4 - B s4) s6) c7 + ((A s4 + B c4) c5 + C s5) s7
//   s = -(((A s4 + B c4) s5 - C c5) c6 + (A c4 - B s4) s6) s7 + ((A s4 + B c4) c5 + C s5) c7
//   a = -((A s4 + B c4) s5 - C c5) s6 + (A c4 - B s4) c6
struct Arm {
  double a, b, c;
};
Arm armTerms(const Trig& t, int row) {
  if (row == 0) return {t.c1 * t.c2 * t.c3 - t.s1 * t.s3, t.c1 * t.s2, t.c1 * t.c2 * t.s3 + t.s1 * t.c3};
  if (row == 1) return {t.s1 * t.c2 * t.c3 + t.c1 * t.s3, t.s1 * t.s2, t.s1 * t.c2 * t.s3 - t.c1 * t.c3};
  return {-t.s2 * t.c3, t.c2, -t.s2 * t.s3};
}
double correctedN(const Trig& t, int row) {
  const Arm m = armTerms(t, row);
  return (((m.a * t.s4 + m.b * t.c4) * t.s5 - m.c * t.c5) * t.c6 + (m.a * t.c4 - m.b * t.s4) * t.s6) * t.c7 +
         ((m.a * t.s4 + m.b * t.c4) * t.c5 + m.c * t.s5) * t.s7;
}
double correctedS(const Trig& t, int row) {
  const Arm m = armTerms(t, row);
  return -(((m.a * t.s4 + m.b * t.c4) * t.s5 - m.c * t.c5) * t.c6 + (m.a * t.c4 - m.b * t.s4) * t.s6) * t.s7 +
         ((m.a * t.s4 + m.b * t.c4) * t.c5 + m.c * t.s5) * t.c7;
}
double correctedA(const Trig& t, int row) {
  const Arm m = armTerms(t, row);
  return -((m.a * t.s4 + m.b * t.c4) * t.s5 - m.c * t.c5) * t.s6 + (m.a * t.c4 - m.b * t.s4) * t.c6;
}

// The printed entries, transcribed as the seed prints them.
double printedN1(const Trig& t) {
  const double a = t.c1 * t.c2 * t.c3 - t.s1 * t.s3, b = t.c1 * t.s2, c = t.c1 * t.c2 * t.s3 + t.s1 * t.c3;
  return (((a * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.c6 + (a * t.c4 - b * t.s4) * t.s6) * t.c7 +
         ((a * t.s4 + b * t.c4) * t.c5 + c * t.s5) * t.s7;
}
double printedS1(const Trig& t) {
  const double a = t.c1 * t.c2 * t.c3 - t.s1 * t.s3, b = t.c1 * t.s2, c = t.c1 * t.c2 * t.s3 + t.s1 * t.c3;
  return -(((a * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.c6 + (a * t.c4 - b * t.s4) * t.s6) * t.s7 +
         ((a * t.s4 + b * t.c4) * t.c5 + c * t.s5) * t.c7;
}
double printedA1(const Trig& t) {
  const double a = t.c1 * t.c2 * t.c3 - t.s1 * t.s3, b = t.c1 * t.s2, c = t.c1 * t.c2 * t.s3 + t.s1 * t.c3;
  return -((a * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.s6 + (a * t.c4 - b * t.s4) * t.c6;
}
// n2 prints (s1c2c3 - c1s3) in its first arm term, (s1c2c3 + c1s3) elsewhere.
double printedN2(const Trig& t) {
  const double a_slip = t.s1 * t.c2 * t.c3 - t.c1 * t.s3;
  const double a = t.s1 * t.c2 * t.c3 + t.c1 * t.s3, b = t.s1 * t.s2, c = t.s1 * t.c2 * t.s3 - t.c1 * t.c3;
  return (((a_slip * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.c6 + (a * t.c4 - b * t.s4) * t.s6) * t.c7 +
         ((a * t.s4 + b * t.c4) * t.c5 + c * t.s5) * t.s7;
}
// s2 prints no sin(theta7) factor on its first bracket.
double printedS2(const Trig& t) {
  const double a = t.s1 * t.c2 * t.c3 + t.c1 * t.s3, b = t.s1 * t.s2, c = t.s1 * t.c2 * t.s3 - t.c1 * t.c3;
  return -(((a * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.c6 + (a * t.c4 - b * t.s4) * t.s6) +
         ((a * t.s4 + b * t.c4) * t.c5 + c * t.s5) * t.c7;
}
double printedA2(const Trig& t) {
  const double a = t.s1 * t.c2 * t.c3 + t.c1 * t.s3, b = t.s1 * t.s2, c = t.s1 * t.c2 * t.s3 - t.c1 * t.c3;
  return -((a * t.s4 + b * t.c4) * t.s5 - c * t.c5) * t.s6 + (a * t.c4 - b * t.s4) * t.c6;
}
double printedN3(const Trig& t) {
  return (((-t.s2 * t.c3 * t.s4 + t.c2 * t.c4) * t.s5 + t.s2 * t.s3 * t.c5) * t.c6 +
          (-t.s2 * t.c3 * t.c4 - t.c2 * t.s4) * t.s6) * t.c7 +
         ((-t.s2 * t.c3 * t.s4 + t.c2 * t.c4) * t.c5 - t.s2 * t.s3 * t.s5) * t.s7;
}
// s3 and a3 print row 2's arm terms (and s3 drops the sin(theta7) factor and flips a sign).
double printedS3(const Trig& t) {
  const double a = t.s1 * t.c2 * t.c3 + t.c1 * t.s3, b = t.s1 * t.s2, c = t.s1 * t.c2 * t.s3 - t.c1 * t.c3;
  return -(((a * t.s4 + b * t.c4) * t.s5 + c * t.c5) * t.c6 + (a * t.c4 - b * t.s4) * t.s6) +
         ((a * t.s4 + b * t.c4) * t.c5 - t.s1 * t.c2 * t.s3 * t.s5) * t.c7;
}
double printedA3(const Trig& t) {
  const double a = t.s1 * t.c2 * t.c3 + t.c1 * t.s3, b = t.s1 * t.s2, c = t.s1 * t.c2 * t.s3 - t.c1 * t.c3;
  return -((a * t.s4 + b * t.c4) * t.s5 + c * t.c5) * t.s6 + (a * t.c4 - b * t.s4) * t.c6;
}

JointVector randomJoints(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  JointVector q(7);
  for (int j = 0; j < 7; ++j) q[j] = angle(rng);
  return q;
}

// Largest |printed - table| over random joints, for one entry (row, column) of R.
template <typename F>
double largestDeviation(F printed, int row, int column) {
  const ChainModel& model = test::wam().model;
  ChainData data(model);
  std::mt19937 rng(71);
  double largest = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const JointVector q = randomJoints(rng);
    forwardKinematics(model, q, data);
    largest = std::max(largest, std::abs(printed(Trig(q)) - data.base_T_ee().linear()(row, column)));
  }
  return largest;
}

TEST(WamSeedErrata, PrintedEntriesThatAreRight) {
  EXPECT_LT(largestDeviation(printedN1, 0, 0), kTolerance) << "n1";
  EXPECT_LT(largestDeviation(printedS1, 0, 1), kTolerance) << "s1";
  EXPECT_LT(largestDeviation(printedA1, 0, 2), kTolerance) << "a1";
  EXPECT_LT(largestDeviation(printedA2, 1, 2), kTolerance) << "a2";
  EXPECT_LT(largestDeviation(printedN3, 2, 0), kTolerance) << "n3";
}

TEST(WamSeedErrata, PrintedEntriesThatAreWrong) {
  // Entries of a rotation matrix lie in [-1, 1]: a deviation above 0.5 is no rounding.
  EXPECT_GT(largestDeviation(printedN2, 1, 0), 0.5) << "n2";
  EXPECT_GT(largestDeviation(printedS2, 1, 1), 0.5) << "s2";
  EXPECT_GT(largestDeviation(printedS3, 2, 1), 0.5) << "s3";
  EXPECT_GT(largestDeviation(printedA3, 2, 2), 0.5) << "a3";
}

TEST(WamSeedErrata, CorrectedEntriesEqualTheTable) {
  for (int row = 0; row < 3; ++row) {
    EXPECT_LT(largestDeviation([row](const Trig& t) { return correctedN(t, row); }, row, 0), kTolerance) << row;
    EXPECT_LT(largestDeviation([row](const Trig& t) { return correctedS(t, row); }, row, 1), kTolerance) << row;
    EXPECT_LT(largestDeviation([row](const Trig& t) { return correctedA(t, row); }, row, 2), kTolerance) << row;
  }
}

}  // namespace
}  // namespace teleop::kin
