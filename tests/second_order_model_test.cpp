// Slow drift in irregular seas: Newman's approximation and the full QTF
// (plugin/src/core/forces/second_order_model.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bhydro/error.h"
#include "bhydro/second_order_model.h"
#include "bhydro/spectral_analysis.h"

namespace bhydro {
namespace {

constexpr double kRhoG = kDefaultDensity * kDefaultGravity;
constexpr double kRadius = 10.0;  // m, the synthetic cylinder's

// A smooth mean drift curve of the shape of a fixed vertical cylinder's (zero in long waves, the
// short-wave reflection limit (2/3) rho g R in short ones; Newman 1967), surge only, plus a
// sway and yaw pattern so that every applied dof is exercised. Per unit amplitude squared.
Vec6 cylinderDrift(double w, double heading) {
  const double kr = w * w / kDefaultGravity * kRadius;
  const double d = (2.0 / 3.0) * kRhoG * kRadius * std::pow(kr, 4) / (1.0 + std::pow(kr, 4));
  Vec6 v = Vec6::Zero();
  v[0] = d * std::cos(heading);
  v[1] = d * std::sin(heading);
  v[5] = 0.3 * kRadius * d * std::sin(2.0 * heading);
  return v;
}

HydroDatabase driftDatabase(const std::vector<double>& headings_deg) {
  HydroDatabase db;
  db.source = "synthetic drift";
  for (int i = 0; i < 60; ++i) db.omega.push_back(0.2 + 0.025 * i);
  for (double h : headings_deg) db.heading.push_back(h * kPi / 180.0);
  db.added_mass.assign(db.omega.size(), Mat6::Zero());
  db.damping.assign(db.omega.size(), Mat6::Zero());
  db.excitation.assign(db.heading.size(), std::vector<CVec6>(db.omega.size(), CVec6::Zero()));
  db.drift_near_field.assign(db.heading.size(), std::vector<Vec6>(db.omega.size(), Vec6::Zero()));
  for (std::size_t h = 0; h < db.heading.size(); ++h)
    for (std::size_t w = 0; w < db.omega.size(); ++w) db.drift_near_field[h][w] = cylinderDrift(db.omega[w], db.heading[h]);
  return db;
}

// A Hermitian QTF with the cylinder's drift on its diagonal and a phase that grows with the
// frequency difference: T(w1, w2) = sqrt(D(w1) D(w2)) exp(i c (w1 - w2)).
constexpr double kQtfPhaseRate = 4.0;  // s
Complex syntheticQtf(double w1, double w2) {
  const double d1 = cylinderDrift(w1, 0.0)[0], d2 = cylinderDrift(w2, 0.0)[0];
  return std::sqrt(d1 * d2) * std::polar(1.0, kQtfPhaseRate * (w1 - w2));
}

DifferenceQtf syntheticQtfTable() {
  std::vector<double> omega;
  for (int i = 0; i < 60; ++i) omega.push_back(0.2 + 0.025 * i);
  DifferenceQtf q = emptyDifferenceQtf(omega, {0.0});
  q.source = "synthetic QTF";
  for (std::size_t i = 0; i < omega.size(); ++i)
    for (std::size_t j = 0; j < omega.size(); ++j) q.values[0][i][j][0] = syntheticQtf(omega[i], omega[j]);
  return q;
}

TEST(SecondOrderModelTest, BichromaticNewmanForceIsTheMeanOfTheTwoDrifts) {
  const HydroDatabase db = driftDatabase({0.0});
  const double A1 = 1.2, A2 = 0.8, w1 = 0.7, w2 = 0.825, p1 = 0.3, p2 = -1.1;  // on the table's grid
  WaveFieldSettings s;
  std::vector<WaveComponent> comps(2);
  comps[0] = {A1, w1, w1 * w1 / s.gravity, 0.0, p1};
  comps[1] = {A2, w2, w2 * w2 / s.gravity, 0.0, p2};
  const WaveField waves(s, comps);
  const SecondOrderModel model = SecondOrderModel::newman(db, waves);
  const double D1 = cylinderDrift(w1, 0.0)[0], D2 = cylinderDrift(w2, 0.0)[0];
  const Vec3 x(5.0, 2.0, 0.0);
  for (double t : {0.0, 7.3, 31.0}) {
    const double th1 = comps[0].wavenumber * x.x() + p1 - w1 * t, th2 = comps[1].wavenumber * x.x() + p2 - w2 * t;
    // Newman (1974): F = A1^2 D1 + A2^2 D2 + 2 A1 A2 (D1 + D2)/2 cos(theta_1 - theta_2).
    const double expected = A1 * A1 * D1 + A2 * A2 * D2 + A1 * A2 * (D1 + D2) * std::cos(th1 - th2);
    const Vec6 f = model.force(waves, t, x, 0.0);
    EXPECT_NEAR(f[0], expected, 1e-9 * std::abs(expected));
    EXPECT_NEAR(f[1], 0.0, 1e-9 * std::abs(expected));
    EXPECT_NEAR(f[2], 0.0, 0.0);
  }
}

TEST(SecondOrderModelTest, RegularWaveGivesTheMeanDriftAsASteadyForce) {
  const HydroDatabase db = driftDatabase({0.0, 45.0, 90.0});
  const double A = 1.5, w = 0.9;
  const WaveField waves = WaveField::regular({}, A, w, 30.0 * kPi / 180.0, 0.4);
  const SecondOrderModel model = SecondOrderModel::newman(db, waves);
  // Heading 30 deg, interpolated linearly between the table's 0 and 45 degrees.
  // Frequency interpolation of the table: the table's own linear interpolant at w.
  const double f = (w - 0.875) / 0.025;
  auto table = [&](double beta) { return Vec6((1 - f) * cylinderDrift(0.875, beta) + f * cylinderDrift(0.9, beta)); };
  const Vec6 expected = (1.0 / 3.0) * table(0.0) + (2.0 / 3.0) * table(kPi / 4);
  for (double t : {0.0, 3.0}) {
    const Vec6 F = model.force(waves, t, Vec3(1, 2, 0), 0.0);
    for (int i : {0, 1, 5}) EXPECT_NEAR(F[i], A * A * expected[i], 1e-9 * A * A * expected.norm()) << i;
  }
  // A body yawed by 30 degrees sees the wave head on: the table's 0 degree drift, surge only in
  // its yawed axes.
  const Vec6 F = model.force(waves, 0.0, Vec3::Zero(), 30.0 * kPi / 180.0);
  EXPECT_NEAR(F[0], A * A * table(0.0)[0], 1e-9 * F.norm());
  EXPECT_NEAR(F[1], 0.0, 1e-9 * F.norm());
}

TEST(SecondOrderModelTest, OneHeadingIsAnAxisymmetricBodyTurnedWithTheWave) {
  const HydroDatabase db = driftDatabase({0.0});
  const double A = 1.0, w = 1.0, beta = 60.0 * kPi / 180.0;
  const WaveField waves = WaveField::regular({}, A, w, beta);
  const SecondOrderModel model = SecondOrderModel::newman(db, waves);
  const Vec6 F = model.force(waves, 0.0, Vec3::Zero(), 0.0);
  const double d = SecondOrderModel::newman(db, WaveField::regular({}, A, w)).force(waves, 0.0, Vec3::Zero(), beta)[0];
  EXPECT_GT(d, 0.0);
  EXPECT_NEAR(F[0], d * std::cos(beta), 1e-9 * d);
  EXPECT_NEAR(F[1], d * std::sin(beta), 1e-9 * d);
}

TEST(SecondOrderModelTest, MissingDriftOrSpreadSeaIsAClearError) {
  HydroDatabase db = driftDatabase({0.0});
  db.drift_near_field.clear();
  const WaveField waves = WaveField::regular({}, 1.0, 1.0);
  try {
    SecondOrderModel::newman(db, waves);
    FAIL() << "no drift accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic drift"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("drift_near_field"), std::string::npos) << e.what();
  }
  std::vector<WaveComponent> comps = {{1.0, 0.8, 0.8 * 0.8 / 9.81, 0.0, 0.0}, {1.0, 0.9, 0.9 * 0.9 / 9.81, 0.5, 0.0}};
  const WaveField spread({}, comps);
  EXPECT_THROW(SecondOrderModel::fromQtf(syntheticQtfTable(), spread), Error);
}

TEST(SecondOrderModelTest, QtfModelOnTheDiagonalIsTheMeanDriftAndIsReal) {
  const DifferenceQtf q = syntheticQtfTable();
  const double A1 = 1.0, A2 = 0.6, w1 = 0.7, w2 = 0.85;
  std::vector<WaveComponent> comps = {{A1, w1, w1 * w1 / 9.81, 0.0, 0.2}, {A2, w2, w2 * w2 / 9.81, 0.0, 1.0}};
  const WaveField waves({}, comps);
  const SecondOrderModel model = SecondOrderModel::fromQtf(q, waves);
  // F = A1^2 T11 + A2^2 T22 + 2 A1 A2 Re{T12 e^{i(th1 - th2)}}; at the table's nodes T is exact.
  for (double t : {0.0, 11.0}) {
    const double th1 = 0.2 - w1 * t, th2 = 1.0 - w2 * t;
    const double expected = A1 * A1 * syntheticQtf(w1, w1).real() + A2 * A2 * syntheticQtf(w2, w2).real() +
                            2 * A1 * A2 * (syntheticQtf(w1, w2) * std::polar(1.0, th1 - th2)).real();
    EXPECT_NEAR(model.force(waves, t, Vec3::Zero(), 0.0)[0], expected, 1e-9 * std::abs(expected));
  }
}

// The slow-drift force spectrum of a fixed body in a JONSWAP sea, estimated from a long record of
// the model's force (Welch), against S_F(mu) = 8 int S(w) S(w + mu) |T(w, w + mu)|^2 dw, in bands
// of mu; and the record's mean against sum A_i^2 T_ii = 2 int S(w) D(w) dw.
struct BandCheck {
  double record_mean = 0.0, predicted_mean = 0.0;
  std::vector<double> measured, predicted;
};

BandCheck slowDriftBands(bool use_qtf) {
  IrregularSeaDef sea;
  sea.spectrum.type = SpectrumType::kJonswap;
  sea.spectrum.hs = 4.0;
  sea.spectrum.tp = 10.0;
  sea.components = use_qtf ? 100 : 200;
  sea.omega_min = 0.35;
  sea.omega_max = 1.6;
  sea.seed = 7;
  const WaveField waves({}, discretiseIrregularSea(sea, kInfiniteDepth));
  const SecondOrderModel model =
      use_qtf ? SecondOrderModel::fromQtf(syntheticQtfTable(), waves) : SecondOrderModel::newman(driftDatabase({0.0}), waves);
  const double dt = 1.0;
  const std::size_t n = 1 << 16;  // 18 h of record
  std::vector<double> f(n);
  BandCheck out;
  for (std::size_t k = 0; k < n; ++k) {
    f[k] = model.force(waves, dt * double(k), Vec3::Zero(), 0.0)[0];
    out.record_mean += f[k] / double(n);
  }
  std::vector<double> omega, density;
  welchSpectrum(f, dt, 2048, omega, density);
  auto modulus = [&](double w1, double w2) {
    return use_qtf ? std::abs(syntheticQtf(w1, w2)) : 0.5 * (cylinderDrift(w1, 0.0)[0] + cylinderDrift(w2, 0.0)[0]);
  };
  for (double w = 0.35; w < 1.6; w += 0.001) out.predicted_mean += 2.0 * spectralDensity(sea.spectrum, w) * cylinderDrift(w, 0.0)[0] * 0.001;
  const double bands[] = {0.02, 0.06, 0.12, 0.2, 0.3};
  for (int b = 0; b + 1 < 5; ++b) {
    double measured = 0.0, predicted = 0.0;
    for (std::size_t k = 0; k < omega.size(); ++k)
      if (omega[k] >= bands[b] && omega[k] < bands[b + 1]) {
        measured += density[k];
        predicted += slowDriftForceSpectrum(sea.spectrum, modulus, omega[k], 0.35, 1.6, 1500);
      }
    out.measured.push_back(measured);
    out.predicted.push_back(predicted);
  }
  return out;
}

// The record's mean within 2 % of 2 int S D dw and each band's force spectrum within 10 % of
// S_F(mu) = 8 int S(w) S(w + mu) |T(w, w + mu)|^2 dw.
void expectSlowDriftMatchesTheFrequencyDomain(bool full_qtf) {
  const BandCheck c = slowDriftBands(full_qtf);
  EXPECT_NEAR(c.record_mean, c.predicted_mean, 0.02 * c.predicted_mean);
  for (std::size_t b = 0; b < c.measured.size(); ++b) {
    std::printf("band %zu: record %.4g, frequency domain %.4g (ratio %.3f)\n", b, c.measured[b], c.predicted[b],
                c.measured[b] / c.predicted[b]);
    EXPECT_NEAR(c.measured[b], c.predicted[b], 0.10 * c.predicted[b]) << "band " << b;
  }
}

TEST(SecondOrderModelTest, NewmanSlowDriftSpectrumMatchesTheFrequencyDomainWithinTenPercent) {
  expectSlowDriftMatchesTheFrequencyDomain(false);
}

TEST(SecondOrderModelTest, QtfSlowDriftSpectrumMatchesTheFrequencyDomainWithinTenPercent) {
  expectSlowDriftMatchesTheFrequencyDomain(true);
}

}  // namespace
}  // namespace bhydro
