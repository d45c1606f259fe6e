// Importers of WAMIT, NEMOH and Capytaine output, on small files written here in each program's
// documented layout, checking the conversion to SI, exp(-i w t), per unit amplitude, A_ij =
// force i due to motion j:
//  * WAMIT: User Manual v7, ch. 5 "Output files" (.1 .3 .3fk .3sc .4 .hst) and ch. 3
//    (nondimensionalisation by rho, g, ULEN);
//  * NEMOH: documentation "Input/Output" (gitlab.com/lheea/Nemoh doc/input-output.rst) and the
//    v2 layout read by WEC-Sim's readNEMOH;
//  * Capytaine: see capytaine_import_test.cpp (NetCDF3 and NetCDF4 written with netCDF-C).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "test_support.h"

using namespace bhydro;

namespace {
using test::errorOf;
}  // namespace

TEST(WamitImport, DimensionalisesAndConjugates) {
  const std::string dir = test::scratchDir("wamit_import");
  // Two periods (T = 10 s, 5 s) plus the zero- and infinite-frequency rows.
  test::writeFile(dir + "/box.1",
                  "  -1.000000E+00     3     3  1.500000E+00\n"
                  "   0.000000E+00     3     3  1.100000E+00\n"
                  "   0.000000E+00     1     5  2.000000E-01\n"
                  "   1.000000E+01     3     3  1.400000E+00  3.000000E-01\n"
                  "   1.000000E+01     1     5  2.500000E-01  4.000000E-02\n"
                  "   1.000000E+01     5     5  7.000000E-01  1.000000E-02\n"
                  "   5.000000E+00     3     3  1.200000E+00  5.000000E-01\n"
                  "   5.000000E+00     1     5  2.200000E-01  6.000000E-02\n"
                  "   5.000000E+00     5     5  6.000000E-01  2.000000E-02\n");
  test::writeFile(dir + "/box.3",
                  "   1.000000E+01   0.000000E+00     3  1.0E+00  0.0E+00  6.000000E-01  8.000000E-01\n"
                  "   1.000000E+01   0.000000E+00     5  1.0E+00  0.0E+00 -1.000000E-01  2.000000E-01\n"
                  "   1.000000E+01   9.000000E+01     3  1.0E+00  0.0E+00  5.000000E-01 -3.000000E-01\n"
                  "   5.000000E+00   0.000000E+00     3  1.0E+00  0.0E+00  4.000000E-01  1.000000E-01\n"
                  "   5.000000E+00   9.000000E+01     3  1.0E+00  0.0E+00  3.000000E-01  2.000000E-01\n");
  test::writeFile(dir + "/box.3fk",
                  "   1.000000E+01   0.000000E+00     3  1.0E+00  0.0E+00  5.000000E-01  7.000000E-01\n");
  test::writeFile(dir + "/box.4",
                  "   5.000000E+00   9.000000E+01     5  1.0E+00  0.0E+00  2.000000E-01  -4.000000E-01\n");
  test::writeFile(dir + "/box.9",
                  "   5.000000E+00   0.000000E+00   0.000000E+00     1  3.0E-01  0.0E+00  3.000000E-01  0.0E+00\n"
                  "   5.000000E+00   0.000000E+00   0.000000E+00     5  2.0E-01  0.0E+00  2.000000E-01  0.0E+00\n"
                  "   5.000000E+00   0.000000E+00   9.000000E+01     1  9.9E-01  0.0E+00  9.900000E-01  0.0E+00\n");
  test::writeFile(dir + "/box.hst",
                  "     3     3  2.000000E+00\n"
                  "     3     5  1.000000E-01\n"
                  "     5     5  3.000000E-01\n");
  WamitOptions o;
  o.ulen = 2.0;
  o.density = 1025.0;
  o.gravity = 9.80665;
  o.reference_point = Vec3(0, 0, -1);
  const HydroDatabase db = importWamit(dir + "/box.1", o);
  const double rho = 1025.0, g = 9.80665, L = 2.0;
  ASSERT_EQ(db.omega.size(), 2u);
  const double w10 = 2 * kPi / 10, w5 = 2 * kPi / 5;
  EXPECT_DOUBLE_EQ(db.omega[0], w10);  // ascending: T = 10 s first
  EXPECT_DOUBLE_EQ(db.omega[1], w5);
  // A = rho L^k Abar (k = 3, 4, 5), B = rho w L^k Bbar.
  EXPECT_DOUBLE_EQ(db.added_mass[1](2, 2), rho * L * L * L * 1.2);
  EXPECT_DOUBLE_EQ(db.added_mass[1](0, 4), rho * std::pow(L, 4) * 0.22);
  EXPECT_DOUBLE_EQ(db.added_mass[0](4, 4), rho * std::pow(L, 5) * 0.7);
  EXPECT_DOUBLE_EQ(db.damping[1](2, 2), rho * w5 * L * L * L * 0.5);
  EXPECT_DOUBLE_EQ(db.damping[0](0, 4), rho * w10 * std::pow(L, 4) * 0.04);
  EXPECT_TRUE(db.has_added_mass_zero && db.has_added_mass_inf);
  EXPECT_DOUBLE_EQ(db.added_mass_zero(2, 2), rho * L * L * L * 1.5);
  EXPECT_DOUBLE_EQ(db.added_mass_inf(2, 2), rho * L * L * L * 1.1);
  EXPECT_DOUBLE_EQ(db.added_mass_inf(0, 4), rho * std::pow(L, 4) * 0.2);
  // X = rho g L^m conj(Xbar) (m = 2 forces, 3 moments); headings in radians, ascending.
  ASSERT_EQ(db.heading.size(), 2u);
  EXPECT_DOUBLE_EQ(db.heading[1], kPi / 2);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][2].real(), rho * g * L * L * 0.6);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][2].imag(), -rho * g * L * L * 0.8);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][4].imag(), -rho * g * L * L * L * 0.2);
  EXPECT_DOUBLE_EQ(db.excitation[1][0][2].imag(), rho * g * L * L * 0.3);
  EXPECT_DOUBLE_EQ(db.excitation[1][1][2].real(), rho * g * L * L * 0.3);
  EXPECT_DOUBLE_EQ(db.froude_krylov[0][0][2].imag(), -rho * g * L * L * 0.7);
  EXPECT_TRUE(db.diffraction.empty());
  // RAO: xi = conj(xibar) / L^n, n = 1 for rotations.
  EXPECT_DOUBLE_EQ(db.rao[1][1][4].real(), 0.2 / L);
  EXPECT_DOUBLE_EQ(db.rao[1][1][4].imag(), 0.4 / L);
  // C = rho g L^k Cbar (k = 2, 3, 4).
  EXPECT_DOUBLE_EQ(db.hydrostatic_stiffness(2, 2), rho * g * L * L * 2.0);
  EXPECT_DOUBLE_EQ(db.hydrostatic_stiffness(2, 4), rho * g * L * L * L * 0.1);
  EXPECT_DOUBLE_EQ(db.hydrostatic_stiffness(4, 4), rho * g * std::pow(L, 4) * 0.3);
  EXPECT_EQ(db.reference_point.z(), -1.0);
  // Mean drift (.9, near field): F = rho g A^2 L^m Fbar, m = 1 forces, 2 moments; the
  // bidirectional row (0, 90 deg) is skipped.
  ASSERT_EQ(db.drift_near_field.size(), 2u);
  EXPECT_DOUBLE_EQ(db.drift_near_field[0][1][0], rho * g * L * 0.3);
  EXPECT_DOUBLE_EQ(db.drift_near_field[0][1][4], rho * g * L * L * 0.2);
  EXPECT_EQ(db.drift_near_field[1][1][0], 0.0);
  EXPECT_TRUE(db.drift_far_field.empty());
  // loadDatabase picks WAMIT by extension or base name (defaults: ULEN = 1).
  EXPECT_EQ(loadDatabase(dir + "/box").omega.size(), 2u);
  EXPECT_DOUBLE_EQ(loadDatabase(dir + "/box.1").added_mass[1](2, 2), kDefaultDensity * 1.2);
}

TEST(WamitImport, FrequencyColumnOption) {
  const std::string dir = test::scratchDir("wamit_iper");
  test::writeFile(dir + "/f.1", "  0.5  3 3  1.0  0.2\n  1.5  3 3  0.9  0.3\n");
  WamitOptions o;
  o.iper = 2;  // PER is w in rad/s
  HydroDatabase db = importWamit(dir + "/f", o);
  EXPECT_DOUBLE_EQ(db.omega[0], 0.5);
  EXPECT_DOUBLE_EQ(db.damping[1](2, 2), kDefaultDensity * 1.5 * 0.3);
  o.iper = 3;  // K L = w^2 L / g
  o.ulen = 1.0;
  db = importWamit(dir + "/f", o);
  EXPECT_NEAR(db.omega[1], std::sqrt(1.5 * kDefaultGravity), 1e-12);
}

TEST(WamitImport, ErrorsNameFileAndLine) {
  const std::string dir = test::scratchDir("wamit_errors");
  test::writeFile(dir + "/bad.1", "  10.0  3 3  1.0  0.2\n  5.0  3 x  1.0  0.2\n");
  std::string e = errorOf([&] { importWamit(dir + "/bad"); });
  EXPECT_NE(e.find("bad.1', line 2"), std::string::npos) << e;
  test::writeFile(dir + "/bad2.1", "  10.0  3 0  1.0  0.2\n");
  e = errorOf([&] { importWamit(dir + "/bad2"); });
  EXPECT_NE(e.find("mode index"), std::string::npos) << e;
  test::writeFile(dir + "/bad3.1", "  10.0  3 3  1.0  0.2\n");
  test::writeFile(dir + "/bad3.3", "  10.0  0.0  3  1.0  0.0  0.5\n");
  e = errorOf([&] { importWamit(dir + "/bad3"); });
  EXPECT_NE(e.find("bad3.3', line 1: expected 7 numbers"), std::string::npos) << e;
  e = errorOf([&] { importWamit(dir + "/none"); });
  EXPECT_NE(e.find("none.1' not found"), std::string::npos) << e;
}

namespace {

// A NEMOH working folder with one body, two frequencies, two headings. A_ij = 1000 i + 10 j + w
// (1-based), B_ij = 100 i + j + w: distinct entries catch a transposition.
std::string writeNemohCase(const std::string& dir, bool degrees) {
  test::writeFile(dir + "/Nemoh.cal",
                  "--- Environment ------------------------------------------------\n"
                  "1000.0    ! RHO   ! KG/M**3   ! Fluid specific volume\n"
                  "9.81      ! G     ! M/S**2    ! Gravity\n"
                  "0.        ! DEPTH ! M         ! Water depth\n"
                  "0.  0.    ! XEFF YEFF ! M     ! Wave measurement point\n"
                  "--- Description of floating bodies -----------------------------\n"
                  "1         ! Number of bodies\n"
                  "--- Body 1 -----------------------------------------------------\n"
                  "cyl.dat   ! Name of mesh file\n"
                  "100 90    ! Number of points and number of panels\n"
                  "6         ! Number of degrees of freedom\n"
                  "1 1. 0. 0. 0. 0. 0.     ! Surge\n"
                  "1 0. 1. 0. 0. 0. 0.     ! Sway\n"
                  "1 0. 0. 1. 0. 0. 0.     ! Heave\n"
                  "2 1. 0. 0. 0. 0. -2.0   ! Roll about a point\n"
                  "2 0. 1. 0. 0. 0. -2.0   ! Pitch about a point\n"
                  "2 0. 0. 1. 0. 0. -2.0   ! Yaw about a point\n");
  const double w[2] = {0.5, 1.0};
  std::ostringstream rad;
  rad << "VARIABLES=\"w (rad/s)\"\n";
  for (int j = 1; j <= 6; ++j) {
    rad << "Zone t=\"Motion of body 1 in DoF " << j << "\",I=  2,F=POINT\n";
    for (double x : w) {
      rad << x;
      for (int i = 1; i <= 6; ++i) rad << "  " << 1000 * i + 10 * j + x << "  " << 100 * i + j + x;
      rad << "\n";
    }
  }
  test::writeFile(dir + "/Results/RadiationCoefficients.tec", rad.str());
  // Force: |F_i| = 10 i + h, phase = 0.1 i + 0.2 h (rad), for heading h (0 -> 0 deg, 1 -> 45 deg).
  auto forces = [&](const std::string& title, double offset) {
    std::ostringstream s;
    s.precision(15);
    s << "VARIABLES=\"w (rad/s)\"";
    for (int i = 1; i <= 6; ++i) s << " \"abs(F" << i << ")\" \"" << (degrees ? "angle(F) (deg)" : "angle(F)") << "\"";
    s << "\n";
    const double beta[2] = {0.0, 45.0};
    for (int h = 0; h < 2; ++h) {
      s << "Zone t=\"" << title << " - beta =    " << beta[h] << " deg\",I=  2,F=POINT\n";
      for (double x : w) {
        s << x;
        for (int i = 1; i <= 6; ++i) {
          const double ph = 0.1 * i + 0.2 * h + offset;
          s << "  " << 10 * i + h + x << "  " << (degrees ? ph * 180.0 / kPi : ph);
        }
        s << "\n";
      }
    }
    return s.str();
  };
  test::writeFile(dir + "/Results/ExcitationForce.tec", forces("Diffraction force", 0.0));
  test::writeFile(dir + "/Results/DiffractionForce.tec", forces("Diffraction force", 0.05));
  test::writeFile(dir + "/Results/FKForce.tec", forces("FKforce", -0.05));
  test::writeFile(dir + "/Mesh/KH.dat",
                  " 0. 0. 0. 0. 0. 0.\n 0. 0. 0. 0. 0. 0.\n 0. 0. 3.0E+05 0. 0. 0.\n"
                  " 0. 0. 0. 1.0E+06 0. 0.\n 0. 0. 0. 0. 1.1E+06 0.\n 0. 0. 0. 0. 0. 0.\n");
  test::writeFile(dir + "/Mesh/Hydrostatics.dat",
                  " XF =   0.000 - XG =   0.000\n YF =   0.000 - YG =   0.000\n ZF =  -1.250 - ZG =  -0.500\n"
                  " Displacement =   39.27\n Waterplane area =   31.4\n");
  return dir;
}

}  // namespace

TEST(NemohImport, ReadsAWorkingFolder) {
  for (bool degrees : {false, true}) {
    const std::string dir = writeNemohCase(test::scratchDir(degrees ? "nemoh_deg" : "nemoh_rad"), degrees);
    const HydroDatabase db = loadDatabase(dir);  // a folder: NEMOH
    EXPECT_EQ(db.density, 1000.0);
    EXPECT_EQ(db.gravity, 9.81);
    EXPECT_TRUE(std::isinf(db.depth));
    EXPECT_EQ(db.reference_point, Vec3(0, 0, -2));
    ASSERT_EQ(db.omega.size(), 2u);
    // A_ij is the force i due to motion j: zone j, column pair i.
    EXPECT_DOUBLE_EQ(db.added_mass[1](2, 4), 1000 * 3 + 10 * 5 + 1.0);
    EXPECT_DOUBLE_EQ(db.added_mass[1](4, 2), 1000 * 5 + 10 * 3 + 1.0);
    EXPECT_DOUBLE_EQ(db.damping[0](0, 5), 100 * 1 + 6 + 0.5);
    ASSERT_EQ(db.heading.size(), 2u);
    EXPECT_NEAR(db.heading[1], kPi / 4, 1e-15);
    // exp(-i w t) as in bullet-hydro: X = |F| exp(i phase), no conjugation.
    const Complex x = db.excitation[1][0][2];
    EXPECT_NEAR(std::abs(x), 10 * 3 + 1 + 0.5, 1e-9);
    EXPECT_NEAR(std::arg(x), 0.3 + 0.2, 1e-9);
    EXPECT_NEAR(std::arg(db.diffraction[0][1][0]), 0.1 + 0.05, 1e-9);
    EXPECT_NEAR(std::arg(db.froude_krylov[0][1][0]), 0.1 - 0.05, 1e-9);
    EXPECT_DOUBLE_EQ(db.hydrostatic_stiffness(2, 2), 3.0e5);
    EXPECT_DOUBLE_EQ(db.center_of_buoyancy.z(), -1.25);
    EXPECT_DOUBLE_EQ(db.volume, 39.27);
  }
}

TEST(NemohImport, ErrorsNameFileAndLine) {
  const std::string dir = writeNemohCase(test::scratchDir("nemoh_errors"), false);
  test::writeFile(dir + "/Results/FKForce.tec",
                  "VARIABLES=\"w (rad/s)\"\nZone t=\"FKforce - beta = 0.0 deg\",I= 2,F=POINT\n 0.5 1 2 3\n");
  const std::string e = errorOf([&] { importNemoh(dir); });
  EXPECT_NE(e.find("FKForce.tec', line 3"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { importNemoh(dir + "/Mesh"); }).find("neither"), std::string::npos);
}

// A body number above the bodies a database may declare (limits::kMaxDatabaseBodies = 100,
// docs/file-formats.md "Limits"): refused by file, line and value.
TEST(NemohImport, BodyNumberAboveTheBodyLimitNamesTheFileLineAndValue) {
  const std::string dir = writeNemohCase(test::scratchDir("nemoh_body_limit"), false);
  const std::string tec = dir + "/Results/RadiationCoefficients.tec";
  std::string text = test::readFile(tec);
  const std::string first = "Motion of body 1 in DoF 1";
  const std::size_t at = text.find(first);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, first.size(), "Motion of body 101 in DoF 1");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  test::writeFile(tec, text);
  const std::string e = errorOf([&] { importNemoh(dir); });
  EXPECT_NE(e.find("RadiationCoefficients.tec', line " + std::to_string(line)), std::string::npos) << e;
  EXPECT_NE(e.find("body 101"), std::string::npos) << e;
  EXPECT_NE(e.find("is not 1..100"), std::string::npos) << e;
}

// NEMOH with two bodies (NEMOH documentation, "Input/Output": one radiation zone per body and
// dof, "Motion of body b in DoF j", rows w then (A, B) for every body's 6 force dofs; force files
// with 6B (|F|, phase) pairs; Nemoh.cal with one "--- Body b ---" block each, its rotation point
// in the type-2 dof lines; v3's per-body Mesh/KH_<b>.dat from 0).
TEST(NemohImport, TwoBodiesWithInteraction) {
  const std::string dir = test::scratchDir("nemoh_two_bodies");
  std::ostringstream cal;
  cal << "--- Environment ------------------------------------------------\n"
         "1025.0    ! RHO   ! KG/M**3   ! Fluid specific volume\n"
         "9.81      ! G     ! M/S**2    ! Gravity\n"
         "100.      ! DEPTH ! M         ! Water depth\n"
         "0.  0.    ! XEFF YEFF ! M     ! Wave measurement point\n"
         "--- Description of floating bodies -----------------------------\n"
         "2         ! Number of bodies\n";
  for (int b = 1; b <= 2; ++b) {
    const double zr = b == 1 ? -0.72 : -21.29;
    cal << "--- Body " << b << " -----------------------------------------------------\n"
        << (b == 1 ? "float.dat" : "spar.dat") << "   ! Name of mesh file\n"
        << "100 90    ! Number of points and number of panels\n"
        << "6         ! Number of degrees of freedom\n"
        << "1 1. 0. 0. 0. 0. 0.     ! Surge\n1 0. 1. 0. 0. 0. 0.     ! Sway\n1 0. 0. 1. 0. 0. 0.     ! Heave\n"
        << "2 1. 0. 0. 0. 0. " << zr << "   ! Roll about a point\n"
        << "2 0. 1. 0. 0. 0. " << zr << "   ! Pitch about a point\n"
        << "2 0. 0. 1. 0. 0. " << zr << "   ! Yaw about a point\n";
  }
  test::writeFile(dir + "/Nemoh.cal", cal.str());
  const double w[2] = {0.5, 1.0};
  // A_ij = 1000 i + 10 j + w over the 12 generalised dofs (1-based i, j).
  std::ostringstream rad;
  rad << "VARIABLES=\"w (rad/s)\"\n";
  for (int b = 1; b <= 2; ++b)
    for (int j = 1; j <= 6; ++j) {
      rad << "Zone t=\"Motion of body " << b << " in DoF " << j << "\",I=  2,F=POINT\n";
      for (double x : w) {
        rad << x;
        for (int i = 1; i <= 12; ++i) rad << "  " << 1000 * i + 10 * (6 * (b - 1) + j) + x << "  " << 0.5 * i + x;
        rad << "\n";
      }
    }
  test::writeFile(dir + "/Results/RadiationCoefficients.tec", rad.str());
  std::ostringstream ex;
  ex << "VARIABLES=\"w (rad/s)\"\n";
  ex << "Zone t=\"Diffraction force - beta =    0.0000 deg\",I=  2,F=POINT\n";
  for (double x : w) {
    ex << x;
    for (int i = 1; i <= 12; ++i) ex << "  " << 10 * i + x << "  " << 0.01 * i;
    ex << "\n";
  }
  test::writeFile(dir + "/Results/ExcitationForce.tec", ex.str());
  const std::string kh = " 0. 0. 0. 0. 0. 0.\n 0. 0. 0. 0. 0. 0.\n 0. 0. K 0. 0. 0.\n 0. 0. 0. 0. 0. 0.\n 0. 0. 0. 0. 0. 0.\n 0. 0. 0. 0. 0. 0.\n";
  test::writeFile(dir + "/Mesh/KH_0.dat", std::string(kh).replace(kh.find('K'), 1, "3.0E+05"));
  test::writeFile(dir + "/Mesh/KH_1.dat", std::string(kh).replace(kh.find('K'), 1, "4.0E+04"));

  const MultiBodyDatabase db = loadMultiBodyDatabase(dir + "/Nemoh.cal");
  ASSERT_EQ(db.bodyCount(), 2u);
  EXPECT_EQ(db.depth, 100.0);
  EXPECT_EQ(db.bodies[0].name, "float");
  EXPECT_EQ(db.bodies[1].name, "spar");
  EXPECT_EQ(db.bodies[1].reference_point, Vec3(0, 0, -21.29));
  // Force on dof i (float heave, 3) due to the motion of dof j (spar heave, 9), and back.
  EXPECT_DOUBLE_EQ(db.added_mass[1](2, 8), 1000 * 3 + 10 * 9 + 1.0);
  EXPECT_DOUBLE_EQ(db.added_mass[0](8, 2), 1000 * 9 + 10 * 3 + 0.5);
  EXPECT_DOUBLE_EQ(db.damping[0](11, 0), 0.5 * 12 + 0.5);
  EXPECT_NEAR(std::abs(db.excitation[0][1][8]), 10 * 9 + 1.0, 1e-12);
  EXPECT_NEAR(std::arg(db.excitation[0][1][8]), 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(db.bodies[0].hydrostatic_stiffness(2, 2), 3.0e5);
  EXPECT_DOUBLE_EQ(db.bodies[1].hydrostatic_stiffness(2, 2), 4.0e4);
  // Never silently body 1: the single-body reader names both.
  const std::string e = errorOf([&] { importNemoh(dir); });
  EXPECT_NE(e.find("2 bodies (1 'float', 2 'spar')"), std::string::npos) << e;
  // A one-body row in a two-body file: the file and line are named.
  test::writeFile(dir + "/Results/ExcitationForce.tec",
                  "VARIABLES=\"w (rad/s)\"\nZone t=\"Diffraction force - beta = 0.0 deg\",I= 2,F=POINT\n"
                  " 0.5 1 0 2 0 3 0 4 0 5 0 6 0\n");
  const std::string e2 = errorOf([&] { readNemoh(dir); });
  EXPECT_NE(e2.find("ExcitationForce.tec', line 3: expected w and 12 (|F|, phase) pairs, found 13"), std::string::npos) << e2;
}
