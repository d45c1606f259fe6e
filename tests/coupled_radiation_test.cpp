// Coupled hydrodynamics of bodies solved together, in the time domain (plugin/src/bullet/
// coupled_radiation.cpp), checked on an RM3-like two-body heaving point absorber: a ring float
// sliding on a spar with a linear power take-off between them, in a regular wave. The time-domain
// float, spar and relative heave amplitudes against the 12 x 12 frequency-domain solution with the
// PTO within 3 % (issue 11), the mean absorbed power against 1/2 c w^2 |x_rel|^2 within 3 %, and
// the kernels' consistency with the table they come from (Ogilvie 1964) within 0.5 %.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "bhydro/bem_multibody.h"
#include "bhydro/coupled_radiation.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/radiation_kernel.h"
#include "bhydro/scene.h"
#include "bhydro/spectral_analysis.h"
#include "point_absorber_scene.h"

namespace bhydro {
namespace {

using test::hullsOf;
using test::kPtoDamping;
using test::kPtoStiffness;

// The frequencies of the kernel table: 0.07 apart to 4.2 rad/s, and 0.005 apart across the
// piston resonance of the 1 m gap between float and spar, where the float's B33 peaks near
// 1.93 rad/s with a half-width of about 0.02 rad/s (and A33 turns negative). On the 0.07 grid
// alone the piecewise-linear B(w) misses the peak's shape, and the kernel, which rings at the
// resonance for minutes, was cut at 2 pi / 0.07 = 90 s: A(w) rebuilt from it was 3 % low at
// 1.4 rad/s (docs/wec-point-absorber.md, "Causes").
const double kGapLow = 1.8, kGapHigh = 2.1;
std::vector<double> kernelFrequencies() {
  std::vector<double> omega;
  for (int i = 1; i <= 60; ++i)
    if (0.07 * i < kGapLow || 0.07 * i > kGapHigh) omega.push_back(0.07 * i);
  for (int i = 1; kGapLow + 0.005 * i < kGapHigh - 1e-9; ++i) omega.push_back(kGapLow + 0.005 * i);
  std::sort(omega.begin(), omega.end());
  return omega;
}
// The kernels' length: the gap resonance's ringing (decay rate about its half-width, 0.02 1/s)
// falls to 1e-3 of its peak in about 300 s.
const double kKernelDuration = 300.0;

TEST(CoupledRadiation, TwoBodyPointAbsorberMatchesTheFrequencyDomainWithItsPto) {
  const double omega = 1.4, amplitude = 0.1, T = 2 * kPi / omega;
  // Bullet's symplectic Euler applies the damping forces (PTO, radiation memory) with the
  // velocity of the step's start, (x_n - x_n-1) / dt, half a step late: an error of first order
  // in dt, measured on the float 1.9 % at 80 steps per period, 1.25 % at 120, 0.93 % at 160
  // (docs/wec-point-absorber.md).
  const int per_period = 120;
  Simulation sim(parseScene(test::pointAbsorberScene(omega, amplitude, T / per_period), "rm3-like"));
  auto& bodies = sim.hydro().bodies();
  const std::vector<bem::MultiBodyHull> hulls = hullsOf(sim);
  // The bodies float where the panel solve sees them (masses from the meshes' displacement).
  for (std::size_t b = 0; b < 2; ++b)
    EXPECT_NEAR(bodies[b]->mass(), 1025.0 * computeHydrostatics(hulls[b].hull, hulls[b].reference_point).volume,
                1e-6 * bodies[b]->mass());
  bem::BemOptions o;
  o.omega = kernelFrequencies();
  o.heading = {0.0};
  o.lid = true;
  o.drift = false;
  const bem::MultiBodyBemResult fd = bem::solveMultiBody(hulls, o);
  // The refined band holds the float's damping peak.
  std::size_t peak = 0;
  for (std::size_t w = 0; w < fd.omega.size(); ++w)
    if (fd.damping[w](2, 2) > fd.damping[peak](2, 2)) peak = w;
  EXPECT_GT(fd.omega[peak], kGapLow + 0.05);
  EXPECT_LT(fd.omega[peak], kGapHigh - 0.05);
  CoupledHydrodynamicsOptions co;
  co.kernel.duration = kKernelDuration;
  addCoupledHydrodynamics(sim.hydro(), {bodies[0].get(), bodies[1].get()}, fd, co);

  // Frequency domain at the wave frequency (one more joint solve there): the 12 x 12 equations
  // with the PTO's stiffness and damping across the two heaves.
  bem::BemOptions one = o;
  one.omega = {omega};
  const bem::MultiBodyBemResult at = bem::solveMultiBody(hulls, one);
  const Eigen::VectorXcd xi =
      bem::solveCoupledMotion(at, 0, 0, bem::relativeDofMatrix(2, 0, 1, 2, kPtoStiffness),
                              bem::relativeDofMatrix(2, 0, 1, 2, kPtoDamping));
  const Complex float_fd = xi[2] * amplitude, spar_fd = xi[8] * amplitude, rel_fd = float_fd - spar_fd;
  // The coefficients the time domain actually integrates: A(w) and B(w) rebuilt from the kernels
  // K_ab on the time domain's grid and the direct A(inf) (Ogilvie 1964). They must equal the
  // table's at the wave frequency within 0.5 % (heave of each body).
  bem::MultiBodyBemResult kk = at;
  {
    KernelOptions ko;
    ko.duration = kKernelDuration;
    ko.time_step = 1e300;
    for (std::size_t a = 0; a < 2; ++a)
      ko.time_step = std::min(ko.time_step, computeRetardationKernel(fd.omega, bem::dampingBlocks(fd, a, a), co.kernel).dt);
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t b = 0; b < 2; ++b) {
        const RetardationKernel k = computeRetardationKernel(fd.omega, bem::dampingBlocks(fd, a, b), ko);
        kk.added_mass[0].block<6, 6>(6 * a, 6 * b) = addedMassFromKernel(k, fd.block(fd.added_mass_inf, a, b), omega);
        kk.damping[0].block<6, 6>(6 * a, 6 * b) = dampingFromKernel(k, omega);
      }
  }
  std::cout << "A33 float: table " << at.added_mass[0](2, 2) << ", from the kernel " << kk.added_mass[0](2, 2)
            << "; B33 float: table " << at.damping[0](2, 2) << ", kernel " << kk.damping[0](2, 2) << "\n"
            << "A33 spar: table " << at.added_mass[0](8, 8) << ", kernel " << kk.added_mass[0](8, 8)
            << "; A float-spar: table " << at.added_mass[0](2, 8) << ", kernel " << kk.added_mass[0](2, 8) << "\n";
  for (int i : {2, 8}) {
    EXPECT_NEAR(kk.added_mass[0](i, i), at.added_mass[0](i, i), 0.005 * at.added_mass[0](i, i)) << "A, DOF " << i;
    EXPECT_NEAR(kk.damping[0](i, i), at.damping[0](i, i), 0.005 * std::abs(at.damping[0](i, i)) + 1.0) << "B, DOF " << i;
  }
  const Eigen::VectorXcd xk =
      bem::solveCoupledMotion(kk, 0, 0, bem::relativeDofMatrix(2, 0, 1, 2, kPtoStiffness),
                              bem::relativeDofMatrix(2, 0, 1, 2, kPtoDamping));

  // Time domain: ramp and settle, then whole periods.
  const BodyCoupling& pto = *sim.hydro().findCoupling("pto");
  const double z_float0 = bodies[0]->state().pose.position.z(), z_spar0 = bodies[1]->state().pose.position.z();
  for (int i = 0; i < per_period * 45; ++i) sim.step();
  const int periods = 8, n = per_period * periods;
  std::vector<double> zf, zs, xr;
  double power = 0.0, mean_float = 0.0, mean_spar = 0.0;
  for (int i = 0; i < n; ++i) {
    sim.step();
    zf.push_back(bodies[0]->state().pose.position.z() - z_float0);
    zs.push_back(bodies[1]->state().pose.position.z() - z_spar0);
    xr.push_back(pto.channel("x_rel"));
    power += pto.channel("power") / n;
    mean_float += zf.back() / n;
    mean_spar += zs.back() / n;
  }
  const double af = std::abs(analyseHarmonicsAt(zf, periods).first);
  const double as = std::abs(analyseHarmonicsAt(zs, periods).first);
  const double ar = std::abs(analyseHarmonicsAt(xr, periods).first);
  std::cout << "float heave: time domain " << af << " m, frequency domain " << std::abs(float_fd) << " m, from the kernels "
            << std::abs(xk[2]) * amplitude << " m\n"
            << "spar heave:  time domain " << as << " m, frequency domain " << std::abs(spar_fd) << " m, from the kernels "
            << std::abs(xk[8]) * amplitude << " m\n"
            << "relative:    time domain " << ar << " m, frequency domain " << std::abs(rel_fd) << " m, from the kernels "
            << std::abs(xk[2] - xk[8]) * amplitude << " m\n"
            << "mean power " << power << " W, 1/2 c w^2 |x_rel|^2 = " << 0.5 * kPtoDamping * omega * omega * ar * ar
            << " W; mean heave offsets " << mean_float << " m (float), " << mean_spar << " m (spar)\n";
  // Floating at the panel solve's draft: the mean positions stay within 1 cm of the start.
  EXPECT_LT(std::abs(mean_float), 0.01);
  EXPECT_LT(std::abs(mean_spar), 0.01);
  // The 3 %, against the table's coefficients and against those rebuilt from the kernels.
  EXPECT_NEAR(af, std::abs(float_fd), 0.03 * std::abs(float_fd));
  EXPECT_NEAR(as, std::abs(spar_fd), 0.03 * std::abs(spar_fd));
  EXPECT_NEAR(ar, std::abs(rel_fd), 0.03 * std::abs(rel_fd));
  EXPECT_NEAR(af, std::abs(xk[2]) * amplitude, 0.03 * af);
  EXPECT_NEAR(as, std::abs(xk[8]) * amplitude, 0.03 * as);
  EXPECT_NEAR(ar, std::abs(xk[2] - xk[8]) * amplitude, 0.03 * ar);
  EXPECT_NEAR(power, 0.5 * kPtoDamping * omega * omega * ar * ar, 0.03 * power);
  // Not a trivially coupled case: the spar moves and the PTO works.
  EXPECT_GT(as, 0.1 * af);
  EXPECT_GT(ar, 0.1 * af);
}

// The power curve of the frequency-domain 12 x 12 solution (docs/wec-point-absorber.md): mean
// power per unit wave amplitude squared, P = 1/2 c w^2 |xi_float - xi_spar|^2, which no heaving
// axisymmetric system can exceed: P <= J / k = rho g^3 / (4 w^3) in deep water (Budal & Falnes
// 1975; Evans 1976: a heaving axisymmetric absorber's capture width is at most lambda / 2 pi).
TEST(CoupledRadiation, PowerCurveStaysBelowTheHeaveAbsorptionLimit) {
  Simulation sim(parseScene(test::pointAbsorberScene(1.0, 0.1, 0.05), "rm3-like"));
  bem::BemOptions o;
  for (double period = 3.0; period <= 12.01; period += 1.0) o.omega.insert(o.omega.begin(), 2 * kPi / period);
  o.heading = {0.0};
  o.lid = true;
  o.drift = false;
  o.compute_limits = false;
  const bem::MultiBodyBemResult r = bem::solveMultiBody(hullsOf(sim), o);
  std::cout << "period (s) | mean power per A^2 (kW/m^2) | limit rho g^3 / 4 w^3 (kW/m^2) | |x_rel| / A\n";
  double best = 0.0;
  for (std::size_t w = r.omega.size(); w-- > 0;) {
    const double omega = r.omega[w];
    const Eigen::VectorXcd xi = bem::solveCoupledMotion(r, w, 0, bem::relativeDofMatrix(2, 0, 1, 2, kPtoStiffness),
                                                        bem::relativeDofMatrix(2, 0, 1, 2, kPtoDamping));
    const double rel = std::abs(xi[2] - xi[8]);
    const double power = 0.5 * kPtoDamping * omega * omega * rel * rel;
    const double limit = 1025.0 * 9.81 * 9.81 * 9.81 / (4 * omega * omega * omega);
    std::cout << 2 * kPi / omega << " | " << power / 1e3 << " | " << limit / 1e3 << " | " << rel << "\n";
    EXPECT_GT(power, 0.0);
    EXPECT_LT(power, limit) << "T = " << 2 * kPi / omega << " s";
    best = std::max(best, power / limit);
  }
  EXPECT_GT(best, 0.05);  // the PTO does absorb a fair share somewhere
}

}  // namespace
}  // namespace bhydro
