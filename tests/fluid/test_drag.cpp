// The drag closures of fluid/drag.hpp against values tabulated from their published formulas, and
// the physics each must obey (force along the slip, none without slip, the low- and high-Re
// limits, cd_factor a plain factor).
//
// The tables were computed independently with python3 and mpmath at 30 digits (mp.dps = 30), for
// water at 20 °C and the paper's beads, from these expressions:
//   rho, mu, d = 998.2, 1.002e-3, 0.008;  w = Re mu / (rho d eps)   (slip speed, m/s)
//   Schiller-Naumann: cd_sn = 24/Re (1 + 0.15 Re**0.687) if Re < 1000 else 0.44
//   Wen-Yu:           force = pi/8 cd_sn rho d**2 eps**(2 - 3.65) w**2
//   DallaValle:       cd_dv = (0.63 + 4.8/sqrt(Re))**2
//   Di Felice:        chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)**2 / 2)
//                     force = pi/8 cd_dv rho d**2 eps**(2 - chi) w**2
//   Beetstra (2007):  F = 10 phi/e**2 + e**2 (1 + 1.5 sqrt(phi))
//                       + 0.413 Re/(24 e**2) (1/e + 3 phi e + 8.4 Re**-0.343)
//                         / (1 + 10**(3 phi) Re**(-(1 + 4 phi)/2)),   e = 1 - phi
//   Tang (2015):      F = 10 phi/e**2 + e**2 (1 + 1.5 sqrt(phi))
//                       + Re (0.11 phi (1 + phi) - 0.00456/e**4 + (0.169 e + 0.0644/e**4)
//                       Re**-0.343)
//   both:             force = 3 pi mu d e F w,   isolated sphere C_d = 24 F(0, Re) / Re
// and printed with mp.nstr(x, 17). Each is checked to 1e-12 relative.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lfb/fluid/drag.hpp"

namespace lfb {

namespace {

constexpr double kDensity = 998.2;       // kg/m³
constexpr double kViscosity = 1.002e-3;  // Pa s
constexpr double kDiameter = 0.008;      // m
constexpr double kRelative = 1e-12;

/// The slip speed [m/s] that gives particle Reynolds number re at liquid fraction eps.
double slip_speed(double re, double eps) {
  return re * kViscosity / (kDensity * kDiameter * eps);
}

void expect_relative(double actual, double expected, double tolerance = kRelative) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected));
}

// Force along the slip, against it never, and nothing at all without slip.
template <class Drag>
void expect_along_the_slip(const Drag& drag) {
  const Vec3 slip{0.03, -0.04, 0.12};  // |w| = 0.13 m/s
  for (double eps : {0.4, 0.6, 0.9, 1.0}) {
    const Vec3 f = drag.force(slip, eps, kDiameter);
    EXPECT_GT(dot(f, slip), 0.0) << "eps " << eps;
    EXPECT_LT(norm(cross(f, slip)), 1e-15 * norm(f) * norm(slip)) << "eps " << eps;
    const Vec3 zero = drag.force({0, 0, 0}, eps, kDiameter);
    EXPECT_EQ(zero.x, 0.0);
    EXPECT_EQ(zero.y, 0.0);
    EXPECT_EQ(zero.z, 0.0);
  }
}

// cd_factor multiplies the force and nothing else.
template <class Drag>
void expect_linear_in_cd_factor() {
  const Drag plain{kDensity, kViscosity, 1.0};
  const Drag scaled{kDensity, kViscosity, 1.3};
  for (double w : {1e-4, 0.01, 0.3, 2.0}) {
    for (double eps : {0.45, 0.7, 1.0}) {
      expect_relative(scaled.force({0, 0, w}, eps, kDiameter).z,
                      1.3 * plain.force({0, 0, w}, eps, kDiameter).z, 1e-15);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------- Wen-Yu

TEST(WenYuDragTable, MatchesSchillerNaumannAndTheVoidageExponent) {
  struct Row {
    double re, eps, cd, force_n;
  };
  const Row rows[] = {
      {0.5, 0.9, 52.472237814423982, 7.6113588624243465e-9},
      {50.0, 0.6, 1.5380955536986356, 9.8005178660788232e-6},
      {500.0, 0.45, 0.56266530162911319, 0.0010245714043065496},
      {999.0, 0.8, 0.43844192142732795, 0.00039024950377073567},
      {2500.0, 0.7, 0.44, 0.0039930303485736531},
  };
  const WenYuDrag drag{kDensity, kViscosity, 1.0};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    expect_relative(WenYuDrag::drag_coefficient(r.re), r.cd);
    expect_relative(drag.force({0, 0, slip_speed(r.re, r.eps)}, r.eps, kDiameter).z, r.force_n);
  }
}

// At low Re the force is Stokes' 3π μ d w times ε^(−2.65) (the ε^(2−3.65) of the closure and the
// ε of Re_p inside 24/Re_p), times Schiller-Naumann's 1 + 0.15 Re^0.687, which tends to 1.
TEST(WenYuDrag, IsStokesDragTimesEpsToTheMinus2Point65AtLowReynoldsNumber) {
  const WenYuDrag drag{kDensity, kViscosity, 1.0};
  struct Row {
    double re, bound;  // bound on F / Stokes − 1
  };
  for (const Row& r : {Row{1e-8, 1e-6}, Row{1e-6, 1.2e-5}, Row{1e-3, 1.4e-3}}) {
    for (double eps : {0.4, 0.6, 1.0}) {
      const double w = slip_speed(r.re, eps);
      const double stokes =
          3.0 * std::numbers::pi * kViscosity * kDiameter * w * std::pow(eps, -2.65);
      const double ratio = drag.force({0, 0, w}, eps, kDiameter).z / stokes;
      EXPECT_NEAR(ratio, 1.0 + 0.15 * std::pow(r.re, 0.687), 1e-12);
      EXPECT_GT(ratio, 1.0);
      EXPECT_LT(ratio, 1.0 + r.bound);
    }
  }
}

// Schiller-Naumann is not continuous where Wen-Yu switches to Newton's 0.44: just below Re = 1000
// it gives 24/1000 (1 + 0.15·1000^0.687) = 0.43829, so C_d and the force jump up by 0.39%.
TEST(WenYuDrag, DragCoefficientJumpsByPoint39PercentAtReynoldsNumber1000) {
  const double below = WenYuDrag::drag_coefficient(std::nextafter(1000.0, 0.0));
  expect_relative(below, 0.43828814001999688, 1e-12);
  EXPECT_EQ(WenYuDrag::drag_coefficient(1000.0), 0.44);
  EXPECT_NEAR(0.44 / below - 1.0, 0.0039057866816223186, 1e-12);
  const WenYuDrag drag{kDensity, kViscosity, 1.0};
  const double eps = 0.7;
  const double w = slip_speed(1000.0, eps);
  const double f_below = drag.force({0, 0, w * (1.0 - 1e-12)}, eps, kDiameter).z;
  const double f_above = drag.force({0, 0, w * (1.0 + 1e-12)}, eps, kDiameter).z;
  EXPECT_NEAR(f_above / f_below - 1.0, 0.0039057866816223186, 1e-9);
}

TEST(WenYuDrag, PointsAlongTheSlipAndScalesWithCdFactor) {
  expect_along_the_slip(WenYuDrag{kDensity, kViscosity, 1.0});
  expect_linear_in_cd_factor<WenYuDrag>();
}

// ------------------------------------------------------------------------------------- Di Felice

TEST(DiFeliceDragTable, MatchesDallaValleAndTheVoidageFunction) {
  struct Row {
    double re, eps, cd, chi, force_n;
  };
  const Row rows[] = {
      {0.5, 0.9, 55.030063625232479, 3.5716041794812596, 7.9167226681587003e-9},
      {31.622776601683793, 0.5, 2.2009921600943351, 3.05, 7.2000870247006736e-6},
      {200.0, 0.6, 0.93975818126162394, 3.2283921396595139, 7.7244689051163442e-5},
      {2000.0, 0.75, 0.54365739127918728, 3.5716041794812596, 0.0023999089494827328},
      {5000.0, 0.95, 0.48703963625232479, 3.6420698587782839, 0.0057971463459269278},
  };
  const DiFeliceDrag drag{kDensity, kViscosity, 1.0};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    expect_relative(DiFeliceDrag::drag_coefficient(r.re), r.cd);
    expect_relative(DiFeliceDrag::voidage_exponent(r.re), r.chi);
    const Vec3 slip{0, 0, slip_speed(r.re, r.eps)};
    expect_relative(drag.force(slip, r.eps, kDiameter).z, r.force_n);
    // The liquid model's entry with ln ε kept for the interval gives the same force.
    expect_relative(drag.force(slip, r.eps, std::log(r.eps), kDiameter).z, r.force_n, 1e-14);
  }
}

TEST(DiFeliceDrag, PointsAlongTheSlipAndScalesWithCdFactor) {
  expect_along_the_slip(DiFeliceDrag{kDensity, kViscosity, 1.0});
  expect_linear_in_cd_factor<DiFeliceDrag>();
}

// The liquid model's path: eight particles at a time with the vector exp and log10. Each lane is
// force() to a few ulp (libmvec's bound is 4 ulp per function) wherever its lane is in the block,
// the table rows included, and a lane without slip gets no force.
TEST(DiFeliceDrag, EightLanesAtOnceAreTheScalarForce) {
  const DiFeliceDrag drag{kDensity, kViscosity, 1.092};
  const double eps_of[] = {0.9, 0.5, 0.6, 0.75, 0.95, 0.38, 0.62, 0.45};
  const double re_of[] = {0.5, 31.622776601683793, 200.0, 2000.0, 5000.0, 3.0, 812.0, 1e-3};
  for (std::size_t shift = 0; shift < DiFeliceDrag::kLanes; ++shift) {
    DiFeliceDrag::Lanes l{};
    Vec3 slip[DiFeliceDrag::kLanes];
    for (std::size_t k = 0; k < DiFeliceDrag::kLanes; ++k) {
      const std::size_t row = (k + shift) % DiFeliceDrag::kLanes;
      const double speed = slip_speed(re_of[row], eps_of[row]);
      slip[k] = Vec3{0.3 * speed, -0.4 * speed, std::sqrt(0.75) * speed};
      l.wx[k] = slip[k].x;
      l.wy[k] = slip[k].y;
      l.wz[k] = slip[k].z;
      l.liquid_fraction[k] = eps_of[row];
      l.log_liquid_fraction[k] = std::log(eps_of[row]);
      l.diameter_m[k] = kDiameter;
    }
    drag.force_lanes(l);
    for (std::size_t k = 0; k < DiFeliceDrag::kLanes; ++k) {
      const std::size_t row = (k + shift) % DiFeliceDrag::kLanes;
      SCOPED_TRACE(re_of[row]);
      const Vec3 f = drag.force(slip[k], eps_of[row], kDiameter);
      expect_relative(l.fx[k], f.x, 1e-14);
      expect_relative(l.fy[k], f.y, 1e-14);
      expect_relative(l.fz[k], f.z, 1e-14);
    }
  }
  DiFeliceDrag::Lanes idle{};
  idle.liquid_fraction[0] = 0.5;
  idle.diameter_m[0] = kDiameter;
  drag.force_lanes(idle);
  for (std::size_t k = 0; k < DiFeliceDrag::kLanes; ++k)
    EXPECT_EQ(idle.fx[k] + idle.fy[k] + idle.fz[k], 0.0);
}

// -------------------------------------------------------------------------------------- Beetstra

TEST(BeetstraDragTable, MatchesEq16) {
  struct Row {
    double solid_fraction, re, dimensionless_drag, force_n;
  };
  const Row rows[] = {
      {0.0, 10.0, 1.629264905045778, 1.5444743769833364e-7},
      {0.1, 1.0, 2.4981602958698112, 2.3681505411544017e-8},
      {0.3, 100.0, 19.688225480212524, 1.8663606936039848e-5},
      {0.5, 500.0, 149.09788492462577, 0.00070669251579449071},
      {0.2, 2000.0, 130.00442451050345, 0.0024647741681429685},
  };
  const BeetstraDrag drag{kDensity, kViscosity, 1.0};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.solid_fraction);
    const double eps = 1.0 - r.solid_fraction;
    expect_relative(BeetstraDrag::dimensionless_drag(r.solid_fraction, r.re), r.dimensionless_drag);
    expect_relative(drag.force({0, 0, slip_speed(r.re, eps)}, eps, kDiameter).z, r.force_n);
  }
}

// The isolated sphere (φ = 0). Beetstra et al. fitted 0.1 ≤ φ ≤ 0.6; at φ = 0 the form keeps
// Stokes' law (F → 1) and the Newton-regime C_d → 0.413 (the high-Re value of Turton & Levenspiel's
// standard curve, approached as Re^−0.343), but in between it departs from the standard drag
// curve: −6% at Re = 1 and 10, +16% at Re = 100, +68% at Re = 1000 against Schiller-Naumann
// (with Newton's 0.44 from Re = 1000 on, as WenYuDrag).
TEST(BeetstraDrag, IsolatedSphereLimitIsStokesAndNewtonButNotTheStandardCurveBetween) {
  EXPECT_NEAR(BeetstraDrag::dimensionless_drag(0.0, 1e-10), 1.0, 1e-12);
  expect_relative(BeetstraDrag::drag_coefficient(1e8), 0.41921334783580644);
  expect_relative(BeetstraDrag::drag_coefficient(1e16), 0.41301127379841056);
  struct Row {
    double re, cd, above_schiller_naumann;
  };
  const Row rows[] = {
      {1.0, 25.9411, -0.060105072463768116},
      {10.0, 3.9102357721098672, -0.058016464164144127},
      {100.0, 1.2653397541014804, 0.15902145173176226},
      {1000.0, 0.73890369658639908, 0.67932658315090699},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    expect_relative(BeetstraDrag::drag_coefficient(r.re), r.cd);
    EXPECT_NEAR(BeetstraDrag::drag_coefficient(r.re) / WenYuDrag::drag_coefficient(r.re) - 1.0,
                r.above_schiller_naumann, 1e-12);
  }
  // At ε = 1 the force is the isolated sphere's (π/8) C_d ρ d² w² with that C_d.
  const BeetstraDrag drag{kDensity, kViscosity, 1.0};
  for (double re : {0.1, 10.0, 1000.0, 4300.0}) {
    const double w = slip_speed(re, 1.0);
    expect_relative(drag.force({0, 0, w}, 1.0, kDiameter).z,
                    std::numbers::pi / 8.0 * BeetstraDrag::drag_coefficient(re) * kDensity *
                        kDiameter * kDiameter * w * w,
                    1e-13);
  }
}

// At low Re both lattice-Boltzmann closures reduce to van der Hoef et al.'s (2005) Stokes-flow
// fit, 10φ/ε² + ε²(1 + 1.5√φ): the Carman-Kozeny pressure drop per particle, times ε.
TEST(BeetstraDrag, AndTangShareTheStokesFlowLimit) {
  struct Row {
    double solid_fraction, stokes_flow;
  };
  const Row rows[] = {
      {0.1, 2.428784636945026}, {0.3, 7.0150250593581338}, {0.6, 37.845903200617956}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.solid_fraction);
    expect_relative(BeetstraDrag::dimensionless_drag(r.solid_fraction, 1e-20), r.stokes_flow);
    expect_relative(TangDrag::dimensionless_drag(r.solid_fraction, 1e-20), r.stokes_flow);
  }
}

TEST(BeetstraDrag, PointsAlongTheSlipAndScalesWithCdFactor) {
  expect_along_the_slip(BeetstraDrag{kDensity, kViscosity, 1.0});
  expect_linear_in_cd_factor<BeetstraDrag>();
}

// ------------------------------------------------------------------------------------------ Tang

TEST(TangDragTable, MatchesEq21) {
  struct Row {
    double solid_fraction, re, dimensionless_drag, force_n;
  };
  const Row rows[] = {
      {0.1, 10.0, 3.6162981198552477, 3.4280980142345317e-7},
      {0.3, 100.0, 17.370595578476162, 1.6466591590360599e-5},
      {0.5, 500.0, 91.424406282677459, 0.0004333323957853934},
      {0.2, 1000.0, 46.815259135076332, 0.00044378890112979441},
  };
  const TangDrag drag{kDensity, kViscosity, 1.0};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.solid_fraction);
    const double eps = 1.0 - r.solid_fraction;
    expect_relative(TangDrag::dimensionless_drag(r.solid_fraction, r.re), r.dimensionless_drag);
    expect_relative(drag.force({0, 0, slip_speed(r.re, eps)}, eps, kDiameter).z, r.force_n);
  }
}

// Tang et al. fitted static arrays with 0.1 ≤ φ ≤ 0.6; extrapolated to φ = 0 the form is 7-18%
// above Schiller-Naumann for 1 ≤ Re ≤ 100, meets it by chance at Re = 1000 and falls far below
// it beyond (0.25 at Re = 10^3.5): no isolated-sphere limit is claimed for it, and none holds.
TEST(TangDrag, IsolatedSphereLimitIsOutsideTheFit) {
  struct Row {
    double re, cd, above_schiller_naumann;
  };
  const Row rows[] = {
      {1.0, 29.49216, 0.068556521739130435},
      {10.0, 4.8333593598277782, 0.164365834973486},
      {100.0, 1.2848424522173233, 0.17688546446797927},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    expect_relative(TangDrag::drag_coefficient(r.re), r.cd);
    EXPECT_NEAR(TangDrag::drag_coefficient(r.re) / WenYuDrag::drag_coefficient(r.re) - 1.0,
                r.above_schiller_naumann, 1e-12);
  }
  expect_relative(TangDrag::drag_coefficient(1000.0), 0.43853684243049267);
  expect_relative(TangDrag::drag_coefficient(std::pow(10.0, 3.5)), 0.25117985715463947);
  EXPECT_NEAR(TangDrag::dimensionless_drag(0.0, 1e-20), 1.0, 1e-12);
}

TEST(TangDrag, PointsAlongTheSlipAndScalesWithCdFactor) {
  expect_along_the_slip(TangDrag{kDensity, kViscosity, 1.0});
  expect_linear_in_cd_factor<TangDrag>();
}

}  // namespace lfb
