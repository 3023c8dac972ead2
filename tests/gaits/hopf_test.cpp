#include "gaits/hopf.hpp"
#include "engine/enum_names.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaits/random.hpp"

namespace gaitsweep::gaits {
namespace {

HopfState run(const HopfParams& p, const PhaseOffsets& phi, HopfState s, double seconds, Integrator integ,
              double dt = 0.001) {
  const int n = static_cast<int>(seconds / dt + 0.5);
  for (int i = 0; i < n; ++i) s = hopf_step(p, phi, s, dt, integ);
  return s;
}

// From random amplitudes in [0, 1] and random phases, every seed gait locks to its offsets within 10 s
// (equal swing and stance frequencies, so the lock is exact) and r converges to sqrt(mu).
TEST(Hopf, ConvergesToAmplitudeAndPhaseOffsetsOfEveryGait) {
  HopfParams p{.mu = 2.0,
               .alpha = 50,
               .w = 1.0,
               .omega_swing = 8 * std::numbers::pi,
               .omega_stance = 8 * std::numbers::pi};
  SplitMix64 rng(7);
  for (Gait g : kSeedGaits) {
    const PhaseOffsets phi = phase_offsets(g);
    for (int trial = 0; trial < 5; ++trial) {
      HopfState s;
      for (int i = 0; i < 4; ++i) {
        s.r[i] = rng.uniform(0.05, 1.0);
        s.theta[i] = rng.uniform(0, 2 * std::numbers::pi);
      }
      for (Integrator integ : {Integrator::euler, Integrator::rk4}) {
        const HopfState end = run(p, phi, s, 10.0, integ);
        for (int i = 0; i < 4; ++i) {
          EXPECT_NEAR(end.r[i], std::sqrt(2.0), 1e-9) << engine::name_of(g);
          EXPECT_GE(end.theta[i], 0.0);
          EXPECT_LT(end.theta[i], 2 * std::numbers::pi);
          for (int j = 0; j < 4; ++j)
            EXPECT_NEAR(wrap_pi(end.theta[j] - end.theta[i] - phi(i, j)), 0.0, 1e-3)
                << engine::name_of(g) << i << j;
        }
      }
    }
  }
}

// One uncoupled oscillator spends time in stance and swing in the ratio omega_swing / omega_stance.
TEST(Hopf, StanceOverSwingTimeIsTheFrequencyRatio) {
  for (auto [sw, st] : {std::pair{16 * std::numbers::pi, 8 * std::numbers::pi},
                        std::pair{16 * std::numbers::pi, 4 * std::numbers::pi},
                        std::pair{18 * std::numbers::pi, 6 * std::numbers::pi}}) {
    HopfParams p{.mu = 1.0, .alpha = 50, .w = 0.0, .omega_swing = sw, .omega_stance = st};
    HopfState s;
    s.r.setOnes();
    int swing = 0, stance = 0;
    const double dt = 1e-4;
    for (int i = 0; i < 200000; ++i) {
      s = hopf_step(p, PhaseOffsets::Zero(), s, dt, Integrator::rk4);
      (s.theta[0] < std::numbers::pi ? swing : stance)++;
    }
    EXPECT_NEAR(static_cast<double>(stance) / swing, sw / st, 0.01 * sw / st);
  }
}

TEST(Hopf, RatesAreEquationOne) {
  HopfParams p{.mu = 1.0,
               .alpha = 60,
               .w = 1.2,
               .omega_swing = 16 * std::numbers::pi,
               .omega_stance = 8 * std::numbers::pi};
  const PhaseOffsets phi = phase_offsets(Gait::trot);
  HopfState s;
  s.r << 0.5, 1.0, 0.2, 0.9;
  s.theta << 0.3, 4.0, 1.0, 5.5;
  const HopfRates d = hopf_rates(p, phi, s);
  EXPECT_DOUBLE_EQ(d.r_dot[0], 60 * (1 - 0.25) * 0.5);
  double expected = 8 * std::numbers::pi;  // theta_1 = 4.0 is in stance
  for (int j : {0, 2, 3}) expected += s.r[j] * 1.2 * std::sin(s.theta[j] - s.theta[1] - phi(1, j));
  EXPECT_NEAR(d.theta_dot[1], expected, 1e-12);
  EXPECT_DOUBLE_EQ(natural_frequency(p, 0.3), 16 * std::numbers::pi);
}

TEST(Hopf, InitialStateIsSeededAndStartsOnRowZero) {
  const PhaseOffsets phi = phase_offsets(Gait::walk);
  const HopfState a = initial_hopf_state(phi, 42);
  const HopfState b = initial_hopf_state(phi, 42);
  const HopfState c = initial_hopf_state(phi, 43);
  EXPECT_EQ(a.r, b.r);
  EXPECT_NE(a.r, c.r);
  EXPECT_TRUE((a.r.array() >= 0).all() && (a.r.array() < 0.1).all());
  EXPECT_NEAR(a.theta[2], 3 * std::numbers::pi / 2, 1e-12);
}

// The Tegotae term (Owaki et al.): theta_dot_i gains - sigma N_i cos(theta_i). A loaded leg is held back near
// lift-off (theta just past 0, cos > 0) and hurried into stance near touch-down (theta just below π, cos <
// 0); an unloaded leg, and every leg with sigma = 0, keeps eq. 1's rate bit for bit.
TEST(Hopf, TegotaeHoldsALoadedLegInStanceAndLeavesTheOthersAlone) {
  HopfParams open{.mu = 1.0,
                  .alpha = 50,
                  .w = 1.0,
                  .omega_swing = 16 * std::numbers::pi,
                  .omega_stance = 4 * std::numbers::pi};
  HopfParams fed = open;
  fed.sigma = 0.1;
  const PhaseOffsets phi = phase_offsets(Gait::trot);
  HopfState s;
  s.r = Eigen::Vector4d(1, 1, 1, 1);
  s.theta = Eigen::Vector4d(0.2, 3.0, 4.0, 5.5);
  const Eigen::Vector4d load(50, 50, 0, 30);
  const HopfRates a = hopf_rates(open, phi, s, load), b = hopf_rates(fed, phi, s, load);
  EXPECT_EQ(a.theta_dot, hopf_rates(open, phi, s).theta_dot);  // sigma 0: the load changes nothing
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(b.theta_dot[i], a.theta_dot[i] - 0.1 * load[i] * std::cos(s.theta[i])) << i;
    EXPECT_EQ(b.r_dot[i], a.r_dot[i]) << i;  // the amplitudes are left alone
  }
  EXPECT_LT(b.theta_dot[0], a.theta_dot[0]);  // loaded just after lift-off: held back
  EXPECT_GT(b.theta_dot[1], a.theta_dot[1]);  // loaded just before touch-down: hurried
  EXPECT_EQ(b.theta_dot[2], a.theta_dot[2]);  // no load, no feedback
  // Over a step, the same: RK4 and Euler both carry the term, and sigma 0 with a load is eq. 1's step.
  for (Integrator integ : {Integrator::euler, Integrator::rk4}) {
    const HopfState x = hopf_step(open, phi, s, 0.001, integ, load),
                    y = hopf_step(open, phi, s, 0.001, integ);
    EXPECT_EQ(x.theta, y.theta);
    EXPECT_LT(hopf_step(fed, phi, s, 0.001, integ, load).theta[0], y.theta[0]);
  }
}

}  // namespace
}  // namespace gaitsweep::gaits
