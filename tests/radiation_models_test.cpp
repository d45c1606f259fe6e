// Radiation memory ForceModels: the convolution against the closed-form steady harmonic force
// -B(w) V cos(w t) + w (A(w) - A(inf)) V sin(w t) (Ogilvie 1964), the state-space model
// against the convolution, independence of the step, passivity, and the frames.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "bhydro/radiation_models.h"
#include "radiation_test_cases.h"

using namespace bhydro;

namespace {

const test::TwoPoleMatrix& cases() {
  static const test::TwoPoleMatrix m;
  return m;
}

const RetardationKernel& kernel() {
  static const RetardationKernel k = computeRetardationKernel(cases().database());
  return k;
}

const RadiationStateSpace& stateSpace() {
  static const RadiationStateSpace s = fitRadiationStateSpace(kernel());
  return s;
}

ForceContext context(double t, double h, const Vec6& v, const Quat& q = Quat::Identity()) {
  ForceContext c;
  c.time = t;
  c.dt = h;
  c.state.pose.orientation = q;
  c.state.linear_velocity = v.head<3>();
  c.state.angular_velocity = v.tail<3>();
  return c;
}

// Drives a model with a prescribed velocity over [0, t_end] with the given steps; calls `sample`
// with (t, wrench as a 6-vector, v) at the start of every substep.
void drive(ForceModel& model, const std::function<Vec6(double)>& v, double t_end,
           const std::function<double(int)>& step, const std::function<void(double, const Vec6&, const Vec6&)>& sample,
           const Quat& q = Quat::Identity()) {
  double t = 0;
  for (int k = 0; t < t_end - 1e-12; ++k) {
    const double h = step(k);
    const Wrench w = model.compute(context(t, h, v(t), q));
    sample(t, w.asVector(), v(t));
    t += h;
    model.endStep(context(t, h, v(t), q));
  }
}

std::unique_ptr<ForceModel> makeModel(bool state_space, RadiationModelOptions o = {}) {
  if (state_space) return std::make_unique<RadiationStateSpaceModel>(stateSpace(), o);
  return std::make_unique<RadiationConvolutionModel>(kernel(), o);
}

}  // namespace

class HarmonicSteadyState : public ::testing::TestWithParam<std::tuple<bool, int, double>> {};

// Steady state of v = V e_j cos(w t): F_i = -B_ij V cos(w t) + w (A_ij(w) - A_ij(inf)) V sin(w t),
// within 1 % of the force amplitude, for every i coupled to j.
TEST_P(HarmonicSteadyState, MatchesFrequencyDomainForce) {
  // Plain variables, not structured bindings: C++17 lambdas cannot capture bindings (clang 14 refuses).
  const bool state_space = std::get<0>(GetParam());
  const int j = std::get<1>(GetParam());
  const double w = std::get<2>(GetParam());
  const auto& m = cases();
  const double V = 1.0;
  auto model = makeModel(state_space);
  const double t_end = kernel().duration() + 20.0;
  Vec6 worst = Vec6::Zero(), amp = Vec6::Zero();
  const Mat6 B = m.B(w), A = m.A(w);
  drive(
      *model, [&](double t) { Vec6 v = Vec6::Zero(); v[j] = V * std::cos(w * t); return v; }, t_end,
      [](int) { return 0.01; },
      [&](double t, const Vec6& f, const Vec6&) {
        if (t < kernel().duration() + 2.0) return;
        for (int i = 0; i < 6; ++i) {
          const double expected = -B(i, j) * V * std::cos(w * t) + w * (A(i, j) - m.A_inf(i, j)) * V * std::sin(w * t);
          worst[i] = std::max(worst[i], std::abs(f[i] - expected));
          amp[i] = std::hypot(B(i, j), w * (A(i, j) - m.A_inf(i, j))) * V;
        }
      });
  for (int i = 0; i < 6; ++i) {
    if (m.e[i][j].k0 == 0) {
      EXPECT_LT(worst[i], 1e-9 * amp[j]) << "uncoupled i = " << i;
      continue;
    }
    EXPECT_LT(worst[i], 0.01 * amp[i]) << "i = " << i << ", j = " << j << ", w = " << w;
    std::printf("%s j=%d w=%.1f: F_%d max error %.3f %% of amplitude\n", state_space ? "state-space" : "convolution", j, w,
                i, 100 * worst[i] / amp[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Radiation, HarmonicSteadyState,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0, 2, 3),
                                            ::testing::Values(0.5, 1.2, 2.5)));

TEST(RadiationModels, StateSpaceAgreesWithConvolution) {
  // An irregular 6-dof velocity, not periodic.
  auto v = [](double t) {
    Vec6 x;
    for (int i = 0; i < 6; ++i)
      x[i] = std::sin(0.7 * t + i) + 0.5 * std::sin((1.9 + 0.1 * i) * t) * std::exp(-0.02 * t) + 0.3 * std::cos(0.31 * t);
    return x;
  };
  auto conv = makeModel(false), ss = makeModel(true);
  std::vector<Vec6> fc, fs;
  drive(*conv, v, 60.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fc.push_back(f); });
  drive(*ss, v, 60.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fs.push_back(f); });
  ASSERT_EQ(fc.size(), fs.size());
  Vec6 scale = Vec6::Zero(), worst = Vec6::Zero();
  for (std::size_t k = 0; k < fc.size(); ++k) {
    scale = scale.cwiseMax(fc[k].cwiseAbs());
    worst = worst.cwiseMax((fc[k] - fs[k]).cwiseAbs());
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(worst[i], 0.02 * scale[i]) << i;
    std::printf("state-space vs convolution, F_%d: max difference %.3f %% of max |F|\n", i, 100 * worst[i] / scale[i]);
  }
}

TEST(RadiationModels, ResultDoesNotDependOnTheStep) {
  auto v = [](double t) {
    Vec6 x = Vec6::Zero();
    x[2] = std::sin(1.1 * t) + 0.4 * std::cos(0.45 * t);
    x[4] = 0.2 * std::sin(0.8 * t);
    return x;
  };
  for (bool state_space : {false, true}) {
    // Force at t = 30 s with h = 0.05, h/2, and irregular steps alternating 0.013 / 0.037.
    auto at30 = [&](const std::function<double(int)>& step) {
      auto model = makeModel(state_space);
      Vec6 out = Vec6::Zero();
      double best = 1e9;
      drive(*model, v, 30.0 + 1e-9, step, [&](double t, const Vec6& f, const Vec6&) {
        if (std::abs(t - 30.0) < best) best = std::abs(t - 30.0), out = f;
      });
      return out;
    };
    const Vec6 a = at30([](int) { return 0.05; });
    const Vec6 b = at30([](int) { return 0.025; });
    const Vec6 c = at30([](int k) { return k % 2 ? 0.037 : 0.013; });  // 0.05 per pair: hits 30 s
    const double scale = a.cwiseAbs().maxCoeff();
    std::printf("%s: |F(h) - F(h/2)| = %.2e, |F(h) - F(irregular)| = %.2e of max |F|\n",
                state_space ? "state space" : "convolution", (a - b).cwiseAbs().maxCoeff() / scale,
                (a - c).cwiseAbs().maxCoeff() / scale);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 2e-3 * scale) << (state_space ? "state space" : "convolution");
    EXPECT_LT((a - c).cwiseAbs().maxCoeff(), 2e-3 * scale) << (state_space ? "state space" : "convolution");
  }
}

TEST(RadiationModels, PrescribedMotionNeverGainsEnergy) {
  // W(T) = int_0^T F . v dt <= 0 for every T: a passive memory (B(w) >= 0) only absorbs.
  auto v = [](double t) {
    Vec6 x;
    for (int i = 0; i < 6; ++i) x[i] = std::exp(-0.05 * t) * std::sin((0.6 + 0.3 * i) * t + i) + 0.3 * std::sin(0.2 * t);
    return x;
  };
  for (bool state_space : {false, true}) {
    auto model = makeModel(state_space);
    double W = 0, W_max = -1e300, P_scale = 0;
    Vec6 f_prev, v_prev;
    bool first = true;
    drive(*model, v, 80.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6& vel) {
      if (!first) W += 0.5 * (f_prev.dot(v_prev) + f.dot(vel)) * 0.02;
      first = false;
      f_prev = f;
      v_prev = vel;
      W_max = std::max(W_max, W);
      P_scale = std::max(P_scale, std::abs(f.dot(vel)));
    });
    EXPECT_LE(W_max, 1e-6 * P_scale) << (state_space ? "state space" : "convolution");
    EXPECT_LT(W, -1.0 * P_scale);  // and it does absorb
  }
}

TEST(RadiationModels, FreeDecayLosesEnergy) {
  // Heave oscillator (m + A33(inf)) x'' + c x = F_mem, semi-implicit Euler as Bullet integrates:
  // the mechanical energy never rises above its start and decays.
  const double m = 8.0e4, c = 3.0e5, M = m + cases().A_inf(2, 2), h = 0.01;
  for (bool state_space : {false, true}) {
    auto model = makeModel(state_space);
    double x = 0.5, v = 0.0, t = 0;
    const double E0 = 0.5 * c * x * x;
    double E_max = 0, W = 0;
    for (int k = 0; k < 6000; ++k) {
      Vec6 vel = Vec6::Zero();
      vel[2] = v;
      const double F = model->compute(context(t, h, vel)).force.z();
      const double v_new = v + h * (-c * x + F) / M;
      W += F * 0.5 * (v + v_new) * h;
      v = v_new;
      x += h * v;
      t += h;
      vel[2] = v;
      model->endStep(context(t, h, vel));
      // Energy of symplectic Euler's shadow Hamiltonian, conserved exactly without damping.
      const double E = 0.5 * M * v * v + 0.5 * c * x * x - 0.5 * h * c * x * v;
      E_max = std::max(E_max, E);
      EXPECT_LE(W, 1e-9 * E0) << "t = " << t;
      if (W > 1e-9 * E0) break;
    }
    EXPECT_LE(E_max, E0 * (1 + 1e-9)) << (state_space ? "state space" : "convolution");
    EXPECT_LT(0.5 * M * v * v + 0.5 * c * x * x, 0.05 * E0);
  }
}

TEST(RadiationModels, HeadingFixedFrameFollowsTheYaw) {
  // Body yawed by 90 degrees moving along world -x: that is +sway in the database axes (whose
  // y axis now points along world -x), so the force equals the sway force of an unyawed body
  // moving along +y, turned by 90 degrees.
  const Quat yaw90(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
  auto vx = [](double t) { Vec6 v = Vec6::Zero(); v[0] = -std::cos(1.1 * t); return v; };
  auto vy = [](double t) { Vec6 v = Vec6::Zero(); v[1] = std::cos(1.1 * t); return v; };
  for (bool state_space : {false, true}) {
    auto yawed = makeModel(state_space), straight = makeModel(state_space);
    std::vector<Vec6> fy, fs;
    drive(*yawed, vx, 30.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fy.push_back(f); }, yaw90);
    drive(*straight, vy, 30.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fs.push_back(f); });
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < fy.size(); ++k) {
      // Rz(90) maps the straight body's (Fx, Fy, ..) to (-Fy, Fx, ..); its moment likewise.
      Vec6 e;
      e << -fs[k][1], fs[k][0], fs[k][2], -fs[k][4], fs[k][3], fs[k][5];
      worst = std::max(worst, (fy[k] - e).cwiseAbs().maxCoeff());
      scale = std::max(scale, fs[k].cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9 * scale);
    EXPECT_GT(scale, 0.0);
    // In world axes (kWorld) the yaw is ignored: surge force from surge motion.
    RadiationModelOptions o;
    o.frame = RadiationFrame::kWorld;
    auto world = makeModel(state_space, o);
    std::vector<Vec6> fw;
    drive(*world, vx, 10.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fw.push_back(f); }, yaw90);
    EXPECT_LT(std::abs(fw.back()[1]), 1e-12);
    EXPECT_GT(std::abs(fw.back()[0]), 0.0);
  }
}

TEST(RadiationModels, ReferencePointOffsetMovesTheMoment) {
  // Database about a point 1 m below the CG: a pure surge velocity is the same there, the moment
  // about the CG gains r x F with r = (0, 0, -1): M_y = -F_x (plus the database's own pitch moment).
  RadiationModelOptions o;
  o.reference_offset = Vec3(0, 0, -1);
  auto v = [](double t) { Vec6 x = Vec6::Zero(); x[0] = std::sin(0.9 * t); return x; };
  auto moved = makeModel(false, o), plain = makeModel(false);
  std::vector<Vec6> fm, fp;
  drive(*moved, v, 20.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fm.push_back(f); });
  drive(*plain, v, 20.0, [](int) { return 0.02; }, [&](double, const Vec6& f, const Vec6&) { fp.push_back(f); });
  for (std::size_t k = 0; k < fm.size(); k += 50) {
    EXPECT_NEAR(fm[k][0], fp[k][0], 1e-9 * (1 + std::abs(fp[k][0])));
    EXPECT_NEAR(fm[k][4], fp[k][4] - fp[k][0], 1e-9 * (1 + std::abs(fp[k][4])));
  }
}

TEST(RadiationModels, HistoryIsTrimmedToTheKernel) {
  RadiationConvolutionModel model(kernel());
  auto v = [](double t) { Vec6 x = Vec6::Ones(); x *= std::sin(t); return x; };
  drive(model, v, 3 * kernel().duration(), [](int) { return 0.05; }, [](double, const Vec6&, const Vec6&) {});
  EXPECT_LE(model.historySize(), static_cast<std::size_t>(kernel().duration() / 0.05) + 3);
}
