// WAMIT as shipped (plugin/src/core/database/wamit_import.cpp): the .out's run parameters (WAMIT
// User Manual v7, 5.1: "Gravity:", "Length scale:", "Water depth:", the BODY PARAMETERS block with
// XBODY, volumes, restoring coefficients, CG, radii of gyration), v7 and v6 layouts; numeric files
// with WAMIT's header line and the printed precision of each file (.3fk/.3sc periods with one digit
// fewer than the .1); several bodies (modes 1..6B); the nondimensionalisation undone with the
// .out's rho, g, ULEN (manual 4.1-4.3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "test_support.h"

using namespace bhydro;

namespace {

using test::errorOf;

// The header and run-parameter part of a WAMIT v7.2 .out for one body (the layout of the
// formatted output file, with its numbers chosen here).
const char* kOutV7 =
    " -----------------------------------------------------------------------\n"
    "\n"
    "                        WAMIT  Version 7.2(x64)        \n"
    "\n"
    " Low-order panel method  (ILOWHI=0)                                     \n"
    "                                                                        \n"
    " Input from Geometric Data File:         buoy.gdf                       \n"
    " Rhino->WAMIT file export (mesh)                                        \n"
    "\n"
    " POTEN run date and starting time:        15-Sep-2016  --  13:45:51     \n"
    "   Period       Time           RAD      DIFF  (max iterations)          \n"
    "   -1.0000    13:47:04          -1                                      \n"
    "    0.0000    13:48:11          -1                                      \n"
    "   10.0000    13:49:15          -1      -1                              \n"
    "    6.2832    13:50:18          -1      -1                              \n"
    "\n"
    " Gravity:     9.80665                Length scale:        2.00000\n"
    " Water depth:        50.00000                                    \n"
    " Logarithmic singularity index:              ILOG =     1\n"
    "\n"
    " BODY PARAMETERS:\n"
    "\n"
    " Total panels:    2500  Waterline panels:    100      Symmetries: none    \n"
    "\n"
    " XBODY =    1.0000 YBODY =    0.0000 ZBODY =   -2.0000 PHIBODY =   0.0\n"
    " Volumes (VOLX,VOLY,VOLZ):           261.364      261.364      261.363    \n"
    " Center of Buoyancy (Xb,Yb,Zb):     0.000000     0.000000    -0.500000\n"
    " Hydrostatic and gravitational restoring coefficients: \n"
    " C(3,3),C(3,4),C(3,5):   19.625      0.32305E-07  0.10000    \n"
    " C(4,4),C(4,5),C(4,6):                32.68      0.11391E-05   0.0000    \n"
    "        C(5,5),C(5,6):                             32.70       0.0000    \n"
    " Center of Gravity  (Xg,Yg,Zg):     0.000000     0.000000    -0.250000\n"
    " Radii of gyration:     2.000000     0.000000     0.000000\n"
    "                        0.000000     2.000000     0.000000\n"
    "                        0.000000     0.000000     3.000000\n"
    "\n"
    " ------------------------------------------------------------------------\n"
    "                            Output from  WAMIT\n"
    " ------------------------------------------------------------------------\n"
    " Wave period (sec) =  1.000000E+01        Wavenumber (kL) =  8.213260E-02\n"
    " Wave period (sec) =  6.283185E+00        Wavenumber (kL) =  2.039432E-01\n";

}  // namespace

TEST(WamitImport, OutV7GivesTheRunParametersAndHeadersAreRead) {
  const std::string dir = test::scratchDir("wamit_out_v7");
  test::writeFile(dir + "/buoy.out", kOutV7);
  // .1 with WAMIT's header line and 7 significant digits; .3 likewise; .3fk with 6 digits.
  test::writeFile(dir + "/buoy.1",
                  " WAMIT Numeric Output -- Filename  buoy.1                      15-Sep-2016  15:01:36\n"
                  "  -1.000000E+00     3     3  1.500000E+00\n"
                  "   0.000000E+00     3     3  1.100000E+00\n"
                  "   1.000000E+01     3     3  1.400000E+00  3.000000E-01\n"
                  "   1.000000E+01     1     5  2.500000E-01  4.000000E-02\n"
                  "   6.283185E+00     3     3  1.200000E+00  5.000000E-01\n"
                  "   6.283185E+00     1     5  2.200000E-01  6.000000E-02\n");
  test::writeFile(dir + "/buoy.3",
                  " WAMIT Numeric Output -- Filename  buoy.3                      15-Sep-2016  15:01:36\n"
                  "   1.000000E+01   0.000000E+00     3  1.000000E+00  0.000000E+00  6.000000E-01  8.000000E-01\n"
                  "   6.283185E+00   0.000000E+00     3  1.000000E+00  0.000000E+00  4.000000E-01  1.000000E-01\n");
  test::writeFile(dir + "/buoy.3fk",
                  " WAMIT Numeric Output -- Filename  buoy.3fk                    15-Sep-2016  15:01:36\n"
                  "  0.100000E+02  0.000000E+00     3  1.000000E+00  0.000000E+00  5.000000E-01  7.000000E-01\n"
                  "  0.628319E+01  0.000000E+00     3  1.000000E+00  0.000000E+00  3.000000E-01  2.000000E-01\n");
  const MultiBodyDatabase db = loadMultiBodyDatabase(dir + "/buoy.out");
  const double rho = kDefaultDensity, g = 9.80665, L = 2.0;
  EXPECT_EQ(db.gravity, g);
  EXPECT_EQ(db.depth, 50.0);
  ASSERT_EQ(db.bodyCount(), 1u);
  EXPECT_EQ(db.bodies[0].name, "buoy");
  EXPECT_EQ(db.bodies[0].reference_point, Vec3(1, 0, -2));  // XBODY
  EXPECT_EQ(db.bodies[0].cg, Vec3(1, 0, -2.25));             // XBODY + (Xg, Yg, Zg)
  EXPECT_DOUBLE_EQ(db.bodies[0].volume, 261.364);            // median of VOLX, VOLY, VOLZ
  // No density in a v7 .out: assumed, with a warning that says so.
  ASSERT_FALSE(db.warnings.empty());
  EXPECT_NE(db.warnings[0].find("no density"), std::string::npos) << db.warnings[0];
  ASSERT_EQ(db.omega.size(), 2u);
  EXPECT_NEAR(db.omega[1], 1.0, 1e-6);
  // The .1 with ULEN = 2 from the .out: A = rho L^3 Abar, B = rho w L^4 Bbar (1-5: mixed).
  EXPECT_DOUBLE_EQ(db.added_mass[1](2, 2), rho * L * L * L * 1.2);
  EXPECT_DOUBLE_EQ(db.damping[1](0, 4), rho * db.omega[1] * std::pow(L, 4) * 0.06);
  EXPECT_DOUBLE_EQ(db.added_mass_inf(2, 2), rho * L * L * L * 1.1);
  // The .3fk's 6-digit period 0.628319E+01 matched to the .1's 6.283185E+00.
  EXPECT_DOUBLE_EQ(db.froude_krylov[0][1][2].real(), rho * g * L * L * 0.3);
  EXPECT_DOUBLE_EQ(db.froude_krylov[0][1][2].imag(), -rho * g * L * L * 0.2);  // conjugated
  EXPECT_DOUBLE_EQ(db.excitation[0][0][2].imag(), -rho * g * L * L * 0.8);
  // Restoring coefficients of the .out: C33 = rho g L^2 Cbar, C35 = rho g L^3, C44 = rho g L^4.
  const Mat6& C = db.bodies[0].hydrostatic_stiffness;
  EXPECT_DOUBLE_EQ(C(2, 2), rho * g * L * L * 19.625);
  EXPECT_DOUBLE_EQ(C(2, 4), rho * g * L * L * L * 0.1);
  EXPECT_DOUBLE_EQ(C(4, 2), C(2, 4));
  EXPECT_DOUBLE_EQ(C(3, 3), rho * g * std::pow(L, 4) * 32.68);
  // Mass from the volume (floating), inertia I_ij = m r_ij |r_ij| from the radii of gyration.
  const double m = rho * 261.364;
  EXPECT_DOUBLE_EQ(db.bodies[0].mass_matrix(0, 0), m);
  EXPECT_DOUBLE_EQ(db.bodies[0].mass_matrix(5, 5), m * 9.0);
  EXPECT_DOUBLE_EQ(db.bodies[0].mass_matrix(0, 4), m * -0.25);  // m z_g couples surge and pitch
  // A scene's values win over the .out: density and ULEN rescale, depth replaces.
  DatabaseOverrides ov;
  ov.density = 1000.0;
  ov.length_scale = 1.0;
  ov.depth = 30.0;
  const MultiBodyDatabase o = loadMultiBodyDatabase(dir + "/buoy.1", ov);
  EXPECT_DOUBLE_EQ(o.added_mass[1](2, 2), 1000.0 * 1.2);
  EXPECT_EQ(o.depth, 30.0);
  EXPECT_TRUE(o.warnings.empty());
  // The single-body API reads the same file through the .out too.
  EXPECT_EQ(loadDatabase(dir + "/buoy.out").reference_point, Vec3(1, 0, -2));
}

TEST(WamitImport, OutV6SeveralBodiesWithCouplingAndDensity) {
  const std::string dir = test::scratchDir("wamit_out_v6");
  // v6 layout: "Water density:" beside the depth, "Body number: N=" blocks, the mass matrix.
  test::writeFile(dir + "/rm3.out",
                  "                        WAMIT  Version 6.4S\n"
                  " Input from Geometric Data Files:\n"
                  "                               N=  1     float.gdf\n"
                  " Unknown gdf file source\n"
                  "                               N=  2     spar.gdf\n"
                  " Unknown gdf file source\n"
                  " Gravity:     9.81000                Length scale:        1.00000\n"
                  " Water depth:        infinite     Water density:      1000.00\n"
                  " BODY PARAMETERS:\n"
                  " Body number: N= 1    Total panels:  1111    Waterline panels:   11      Symmetries: none\n"
                  " XBODY =    0.0000 YBODY =    0.0000 ZBODY =   -0.7200 PHIBODY =   0.0\n"
                  " Volumes (VOLX,VOLY,VOLZ):      725.8 725.8 725.8\n"
                  " Center of Buoyancy (Xb,Yb,Zb): 0.0 0.0 -0.5\n"
                  " Hydrostatic and gravitational restoring coefficients:\n"
                  " C(3,3),C(3,4),C(3,5): 1.0E+02 0.0 0.0\n"
                  " C(4,4),C(4,5),C(4,6):               5.0E+03 0.0 0.0\n"
                  "        C(5,5),C(5,6):                             5.0E+03 0.0\n"
                  " Center of Gravity  (Xg,Yg,Zg): 0.0 0.0 0.0\n"
                  " Global body and external mass matrix:        \n"
                  "  7.2700E+05  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00\n"
                  "  0.0000E+00  7.2700E+05  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00\n"
                  "  0.0000E+00  0.0000E+00  7.2700E+05  0.0000E+00  0.0000E+00  0.0000E+00\n"
                  "  0.0000E+00  0.0000E+00  0.0000E+00  2.0900E+07  0.0000E+00  0.0000E+00\n"
                  "  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  2.1300E+07  0.0000E+00\n"
                  "  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  3.7100E+07\n"
                  " Body number: N= 2    Total panels:  1111    Waterline panels:   11      Symmetries: none\n"
                  " XBODY =    0.0000 YBODY =    0.0000 ZBODY =  -21.2900 PHIBODY =   0.0\n"
                  " Volumes (VOLX,VOLY,VOLZ):      886.7 886.7 886.7\n"
                  " C(3,3),C(3,4),C(3,5): 2.9E+01 0.0 0.0\n"
                  " C(4,4),C(4,5),C(4,6):               1.0E+03 0.0 0.0\n"
                  "        C(5,5),C(5,6):                             1.0E+03 0.0\n"
                  " Center of Gravity  (Xg,Yg,Zg): 0.0 0.0 0.0\n");
  // Modes 1..12: body 1's heave is 3, body 2's heave 9; the coupling (3, 9) is in the file.
  test::writeFile(dir + "/rm3.1",
                  " WAMIT Numeric Output -- Filename  rm3.1                    06-Dec-2016  20:06:05\n"
                  "  0.1000000E+02     3     3  1.000000E+00  2.000000E-01\n"
                  "  0.1000000E+02     3     9 -1.000000E-01  3.000000E-02\n"
                  "  0.1000000E+02     9     3 -1.000000E-01  3.000000E-02\n"
                  "  0.1000000E+02     9     9  4.000000E+00  5.000000E-03\n"
                  "  0.5000000E+01     3     3  9.000000E-01  4.000000E-01\n"
                  "  0.5000000E+01     9     9  3.000000E+00  6.000000E-03\n");
  test::writeFile(dir + "/rm3.3",
                  " WAMIT Numeric Output -- Filename  rm3.3                    06-Dec-2016  20:06:05\n"
                  "  0.1000000E+02  0.000000E+00     3  1.0E+02  0.0E+00  1.000000E+02  0.000000E+00\n"
                  "  0.1000000E+02  0.000000E+00     9  2.0E+01  0.0E+00  2.000000E+01  1.000000E+00\n"
                  "  0.5000000E+01  0.000000E+00     3  9.0E+01  0.0E+00  9.000000E+01  0.000000E+00\n"
                  "  0.5000000E+01  0.000000E+00     9  1.0E+01  0.0E+00  1.000000E+01  2.000000E+00\n");
  const MultiBodyDatabase db = loadMultiBodyDatabase(dir + "/rm3.out");
  ASSERT_EQ(db.bodyCount(), 2u);
  EXPECT_EQ(db.density, 1000.0);  // from the v6 .out: no warning
  EXPECT_TRUE(db.warnings.empty());
  EXPECT_TRUE(std::isinf(db.depth));
  EXPECT_EQ(db.bodies[0].name, "float");
  EXPECT_EQ(db.bodies[1].name, "spar");
  EXPECT_EQ(db.bodies[1].reference_point, Vec3(0, 0, -21.29));
  const double rho = 1000.0, g = 9.81;
  ASSERT_EQ(db.added_mass[0].rows(), 12);
  EXPECT_DOUBLE_EQ(db.added_mass[0](2, 8), rho * -0.1);        // T = 10 s is the lower frequency
  EXPECT_DOUBLE_EQ(db.added_mass[1](8, 8), rho * 3.0);
  EXPECT_DOUBLE_EQ(db.damping[0](8, 2), rho * (2 * kPi / 10) * 0.03);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][8].imag(), -rho * g * 1.0);
  EXPECT_DOUBLE_EQ(db.bodies[1].hydrostatic_stiffness(2, 2), rho * g * 29.0);
  EXPECT_DOUBLE_EQ(db.bodies[0].mass_matrix(3, 3), 2.09e7);
  // One body of several is named, never guessed.
  const std::string e = errorOf([&] { loadDatabase(dir + "/rm3.out"); });
  EXPECT_NE(e.find("2 bodies"), std::string::npos) << e;
  EXPECT_NE(e.find("'spar'"), std::string::npos) << e;
  const HydroDatabase spar = selectBody(db, 2);
  EXPECT_DOUBLE_EQ(spar.added_mass[0](2, 2), rho * 4.0);
  EXPECT_EQ(spar.reference_point, Vec3(0, 0, -21.29));
}

TEST(WamitImport, ErrorsNameFileLineAndValue) {
  const std::string dir = test::scratchDir("wamit_out_errors");
  test::writeFile(dir + "/a.out", kOutV7);
  test::writeFile(dir + "/a.1", "   1.000000E+01     3     3  1.4E+00  3.0E-01\n   6.283185E+00     3     3  1.2E+00  5.0E-01\n");
  // A period that matches none of the .1's (7.0 s): the file, line and value are named.
  test::writeFile(dir + "/a.3fk",
                  " WAMIT Numeric Output -- Filename  a.3fk\n"
                  "  0.100000E+02  0.000000E+00     3  1.0E+00  0.0E+00  5.0E-01  7.0E-01\n"
                  "  0.700000E+01  0.000000E+00     3  1.0E+00  0.0E+00  3.0E-01  2.0E-01\n");
  std::string e = errorOf([&] { loadMultiBodyDatabase(dir + "/a.out"); });
  EXPECT_NE(e.find("a.3fk', line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("PER = 7"), std::string::npos) << e;
  EXPECT_NE(e.find("nearest there: PER = 6.283185"), std::string::npos) << e;
  // A mode beyond the .out's one body.
  test::writeFile(dir + "/b.out", kOutV7);
  test::writeFile(dir + "/b.1", "   1.000000E+01     3     9  1.4E+00  3.0E-01\n");
  e = errorOf([&] { loadMultiBodyDatabase(dir + "/b.out"); });
  EXPECT_NE(e.find("mode index 9"), std::string::npos) << e;
  EXPECT_NE(e.find("1 bodies"), std::string::npos) << e;
  // A malformed parameter line of the .out.
  test::writeFile(dir + "/c.out", " Gravity:     n/a                Length scale:        1.00000\n");
  test::writeFile(dir + "/c.1", "   1.000000E+01     3     3  1.4E+00  3.0E-01\n");
  e = errorOf([&] { loadMultiBodyDatabase(dir + "/c.out"); });
  EXPECT_NE(e.find("c.out', line 1"), std::string::npos) << e;
  EXPECT_NE(e.find("Gravity:"), std::string::npos) << e;
  // Text in the middle of a numeric file (only the first line may be a header).
  test::writeFile(dir + "/d.1", "   1.000000E+01     3     3  1.4E+00  3.0E-01\n oops\n");
  e = errorOf([&] { loadMultiBodyDatabase(dir + "/d.1"); });
  EXPECT_NE(e.find("d.1', line 2: not a line of numbers: ' oops'"), std::string::npos) << e;
}

// A mode index above the bodies a database may declare (limits::kMaxDatabaseBodies = 100 bodies,
// 600 modes; docs/file-formats.md "Limits"): refused by file, line and value, as 600 is not.
TEST(WamitImport, ModeIndexAboveTheBodyLimitNamesTheFileLineAndValue) {
  const std::string dir = test::scratchDir("wamit_mode_limit");
  test::writeFile(dir + "/a.1", "   1.000000E+01     3     3  1.4E+00  3.0E-01\n   1.000000E+01   601     3  1.4E+00  3.0E-01\n");
  const std::string e = errorOf([&] { loadMultiBodyDatabase(dir + "/a.1"); });
  EXPECT_NE(e.find(dir + "/a.1', line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("mode index 601 is not 1..6B"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 100 bodies, 600 modes"), std::string::npos) << e;
  // Mode 600 (body 100) passes the limit; what stops it is the missing modes, not the limit.
  test::writeFile(dir + "/b.1", "   1.000000E+01     3     3  1.4E+00  3.0E-01\n   1.000000E+01   600     3  1.4E+00  3.0E-01\n");
  const std::string e600 = errorOf([&] { loadMultiBodyDatabase(dir + "/b.1"); });
  EXPECT_EQ(e600.find("mode index 600 is not"), std::string::npos) << e600;
}

// IPEROUT from the .out: the .out heads its results with "Wave period (sec) = T" whatever
// IPEROUT, so a .1 whose PER column is w (2), K L = w^2 L / g (3) or the finite-depth k L (4,
// k tanh(k h) = w^2 / g) reads back to the same frequencies as with periods (1).
TEST(WamitImport, IperoutIsReadFromTheOut) {
  const double g = 9.80665, L = 2.0, h = 50.0;  // kOutV7's gravity, ULEN and depth
  const double omega[2] = {2 * 3.14159265358979323846 / 10.0, 1.0};
  auto finiteDepthK = [&](double w) {  // Newton on w^2 = g k tanh(k h)
    double k = w * w / g;
    for (int it = 0; it < 50; ++it) {
      const double f = g * k * std::tanh(k * h) - w * w;
      const double df = g * std::tanh(k * h) + g * k * h / std::pow(std::cosh(k * h), 2);
      k -= f / df;
    }
    return k;
  };
  for (int iper : {1, 2, 3, 4}) {
    const std::string dir = test::scratchDir("wamit_iperout_" + std::to_string(iper));
    test::writeFile(dir + "/buoy.out", kOutV7);
    std::string one;
    for (int w = 0; w < 2; ++w) {
      const double per = iper == 1 ? 2 * 3.14159265358979323846 / omega[w]
                         : iper == 2 ? omega[w]
                         : iper == 3 ? omega[w] * omega[w] * L / g
                                     : finiteDepthK(omega[w]) * L;
      char row[128];
      std::snprintf(row, sizeof row, "  %14.6E     3     3  %12.6E  %12.6E\n", per, 1.4 - 0.2 * w, 0.3 + 0.2 * w);
      one += row;
    }
    test::writeFile(dir + "/buoy.1", one);
    const MultiBodyDatabase db = loadMultiBodyDatabase(dir + "/buoy.out");
    ASSERT_EQ(db.omega.size(), 2u) << "IPEROUT " << iper;
    EXPECT_NEAR(db.omega[0], omega[0], 2e-6) << "IPEROUT " << iper;
    EXPECT_NEAR(db.omega[1], omega[1], 2e-6) << "IPEROUT " << iper;
    EXPECT_NEAR(db.added_mass[1](2, 2), kDefaultDensity * L * L * L * 1.2, 1e-9 * db.added_mass[1](2, 2)) << "IPEROUT " << iper;
  }
  // A PER column that is none of the .out's periods in any meaning is an error naming both files.
  const std::string dir = test::scratchDir("wamit_iperout_none");
  test::writeFile(dir + "/buoy.out", kOutV7);
  test::writeFile(dir + "/buoy.1", "   3.300000E+00     3     3  1.4E+00  3.0E-01\n");
  const std::string e = errorOf([&] { loadMultiBodyDatabase(dir + "/buoy.out"); });
  EXPECT_TRUE(test::contains(e, dir + "/buoy.1") && test::contains(e, dir + "/buoy.out") && test::contains(e, "IPEROUT") &&
              test::contains(e, "3.3"))
      << e;
}
