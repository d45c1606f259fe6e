// bullet-hydro JSON and WEC-Sim BEMIO HDF5 databases: exact round trips, the strict reader's
// messages, and BEMIO's normalisation (rho, rho w, rho g) and exp(+i w t) phase convention,
// checked on a file laid out as WEC-Sim's writeBEMIOH5.m writes it (WEC-Sim documentation,
// "BEMIO" section; MATLAB writes vectors as [N][1] and the depth as the string "infinite").
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/radiation_kernel.h"
#include "test_support.h"

using namespace bhydro;

namespace {

HydroDatabase syntheticDatabase(bool optional_parts = true) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HydroDatabase db;
  db.source = "synthetic";
  db.density = 1025.0;
  db.gravity = 9.80665;
  db.depth = 37.5;
  db.reference_point = Vec3(0.1, -0.2, -1.3);
  db.omega = {0.2, 0.55, 2.0 / 3.0, 1.1};
  db.heading = {0.0, kPi / 4, kPi / 2};
  for (double w : db.omega) {
    Mat6 a, b;
    for (int i = 0; i < 36; ++i) {
      a(i) = 1e5 * u(rng) / 3.0;
      b(i) = 1e4 * u(rng) * w;
    }
    db.added_mass.push_back(a);
    db.damping.push_back(b);
  }
  auto table = [&] {
    std::vector<std::vector<CVec6>> t(db.heading.size(), std::vector<CVec6>(db.omega.size()));
    for (auto& h : t)
      for (auto& v : h)
        for (int k = 0; k < 6; ++k) v[k] = Complex(1e5 * u(rng) / 7.0, 1e5 * u(rng) / 11.0);
    return t;
  };
  db.excitation = table();
  db.froude_krylov = table();
  db.diffraction = table();
  for (int i = 0; i < 36; ++i) db.hydrostatic_stiffness(i) = 1e6 * u(rng) / 13.0;
  db.volume = 12.345678901234567;
  db.center_of_buoyancy = Vec3(0.01, 0.02, -0.75);
  if (optional_parts) {
    db.has_added_mass_inf = true;
    db.has_added_mass_zero = true;
    for (int i = 0; i < 36; ++i) {
      db.added_mass_inf(i) = 1e5 * u(rng) / 9.0;
      db.added_mass_zero(i) = 1e5 * u(rng) / 17.0;
      db.mass_matrix(i) = 1e4 * u(rng);
    }
    db.rao = table();
    db.drift_near_field.assign(db.heading.size(), std::vector<Vec6>(db.omega.size()));
    db.drift_far_field.assign(db.heading.size(), std::vector<Vec6>(db.omega.size()));
    for (std::size_t h = 0; h < db.heading.size(); ++h)
      for (std::size_t w = 0; w < db.omega.size(); ++w)
        for (int k = 0; k < 6; ++k) {
          db.drift_near_field[h][w][k] = 1e3 * u(rng) / 3.0;
          db.drift_far_field[h][w][k] = 1e3 * u(rng) / 7.0;
        }
  }
  return db;
}

// |a - b| <= ulps * eps * max(|a|, |b|): the rounding of one multiply and one divide.
bool close(double a, double b, double ulps) {
  return std::abs(a - b) <= ulps * 2.220446049250313e-16 * std::max(std::abs(a), std::abs(b));
}

void expectEqual(const HydroDatabase& a, const HydroDatabase& b, double ulps) {
  auto eq = [&](double x, double y, const std::string& what) {
    if (ulps == 0) EXPECT_EQ(x, y) << what;
    else EXPECT_TRUE(close(x, y, ulps)) << what << ": " << x << " vs " << y;
  };
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.omega, b.omega);
  ASSERT_EQ(a.heading.size(), b.heading.size());
  for (std::size_t h = 0; h < a.heading.size(); ++h) EXPECT_NEAR(a.heading[h], b.heading[h], 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.reference_point[i], b.reference_point[i]);
  ASSERT_EQ(a.added_mass.size(), b.added_mass.size());
  for (std::size_t w = 0; w < a.omega.size(); ++w)
    for (int i = 0; i < 36; ++i) {
      eq(a.added_mass[w](i), b.added_mass[w](i), "added_mass");
      eq(a.damping[w](i), b.damping[w](i), "damping");
    }
  EXPECT_EQ(a.has_added_mass_inf, b.has_added_mass_inf);
  EXPECT_EQ(a.has_added_mass_zero, b.has_added_mass_zero);
  for (int i = 0; i < 36; ++i) {
    eq(a.added_mass_inf(i), b.added_mass_inf(i), "added_mass_inf");
    eq(a.added_mass_zero(i), b.added_mass_zero(i), "added_mass_zero");
    eq(a.hydrostatic_stiffness(i), b.hydrostatic_stiffness(i), "stiffness");
    eq(a.mass_matrix(i), b.mass_matrix(i), "mass_matrix");
  }
  EXPECT_EQ(a.volume, b.volume);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.center_of_buoyancy[i], b.center_of_buoyancy[i]);
  auto ctab = [&](const std::vector<std::vector<CVec6>>& x, const std::vector<std::vector<CVec6>>& y,
                  const std::string& what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    for (std::size_t h = 0; h < x.size(); ++h) {
      ASSERT_EQ(x[h].size(), y[h].size()) << what;
      for (std::size_t w = 0; w < x[h].size(); ++w)
        for (int k = 0; k < 6; ++k) {
          eq(x[h][w][k].real(), y[h][w][k].real(), what + ".re");
          eq(x[h][w][k].imag(), y[h][w][k].imag(), what + ".im");
        }
    }
  };
  ctab(a.excitation, b.excitation, "excitation");
  ctab(a.froude_krylov, b.froude_krylov, "froude_krylov");
  ctab(a.diffraction, b.diffraction, "diffraction");
  ctab(a.rao, b.rao, "rao");
  auto rtab = [&](const std::vector<std::vector<Vec6>>& x, const std::vector<std::vector<Vec6>>& y,
                  const std::string& what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    for (std::size_t h = 0; h < x.size(); ++h)
      for (std::size_t w = 0; w < x[h].size(); ++w)
        for (int k = 0; k < 6; ++k) eq(x[h][w][k], y[h][w][k], what);
  };
  rtab(a.drift_near_field, b.drift_near_field, "drift_near_field");
  rtab(a.drift_far_field, b.drift_far_field, "drift_far_field");
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string errorOf(const std::string& text) {
  try {
    databaseFromJsonString(text, "bad.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DatabaseJson, RoundTripIsBitExact) {
  const std::string dir = test::scratchDir("database_json");
  const HydroDatabase db = syntheticDatabase();
  saveDatabase(db, dir + "/db.json");
  const HydroDatabase back = loadDatabase(dir + "/db.json");
  expectEqual(db, back, 0.0);
  EXPECT_EQ(back.source, dir + "/db.json");
}

TEST(DatabaseJson, MinimalDatabaseAndInfiniteDepth) {
  HydroDatabase db = syntheticDatabase(false);
  db.depth = kInfiniteDepth;
  db.excitation.clear();
  const std::string text = databaseToJsonString(db);
  EXPECT_NE(text.find("\"depth\": \"inf\""), std::string::npos);
  EXPECT_EQ(text.find("\"rao\""), std::string::npos);
  EXPECT_EQ(text.find("\"added_mass_inf\""), std::string::npos);
  EXPECT_NE(text.find("\"time_convention\": \"exp(-i omega t)\""), std::string::npos);
  const HydroDatabase back = databaseFromJsonString(text, "mem");
  expectEqual(db, back, 0.0);
  EXPECT_TRUE(std::isinf(back.depth));
}

TEST(DatabaseJson, KeysAndLayoutAsSpecified) {
  const HydroDatabase db = syntheticDatabase();
  const std::string dir = test::scratchDir("database_json_layout");
  saveDatabaseJson(db, dir + "/db.json");
  const std::string text = readText(dir + "/db.json");
  for (const char* key : {"omega", "added_mass", "damping", "added_mass_inf", "added_mass_zero", "heading_deg",
                          "excitation", "froude_krylov", "diffraction", "rao", "drift_near_field",
                          "drift_far_field", "hydrostatics", "stiffness", "volume", "center_of_buoyancy",
                          "reference_point", "rho", "g", "depth", "time_convention"})
    EXPECT_NE(text.find(std::string("\"") + key + "\""), std::string::npos) << key;
  // heading_deg in degrees: 45 for pi/4.
  const HydroDatabase back = databaseFromJsonString(text, "x");
  EXPECT_NE(text.find("45"), std::string::npos);
  EXPECT_DOUBLE_EQ(back.heading[1], kPi / 4);
}

TEST(DatabaseJson, StrictReaderNamesTheKey) {
  const std::string good = databaseToJsonString(syntheticDatabase());
  auto mutate = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    t.replace(pos, from.size(), to);
    return errorOf(t);
  };
  // Unknown key (a typo).
  std::string e = mutate("\"excitation\"", "\"exitation\"");
  EXPECT_NE(e.find("'exitation'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  // Missing required key.
  e = mutate("\"omega\"", "\"omega_\"");
  EXPECT_NE(e.find("'omega'"), std::string::npos) << e;
  // Wrong time convention.
  e = mutate("exp(-i omega t)", "exp(+i omega t)");
  EXPECT_NE(e.find("time_convention"), std::string::npos) << e;
  // Wrong type.
  e = mutate("\"rho\": 1025.0", "\"rho\": \"water\"");
  EXPECT_NE(e.find("'rho'"), std::string::npos) << e;
  // Depth string other than "inf".
  e = mutate("\"depth\": 37.5", "\"depth\": \"deep\"");
  EXPECT_NE(e.find("'depth'"), std::string::npos) << e;
  // Syntax error: reported with a line number.
  e = errorOf("{\n\"omega\": [1,\n2,,]\n}");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;

  // Shape errors, from a parsed copy.
  auto shapeError = [&](auto edit) {
    HydroDatabase db = syntheticDatabase();
    std::string text = databaseToJsonString(db);
    edit(text);
    return errorOf(text);
  };
  e = shapeError([](std::string& t) {
    // Drop the last frequency from 'omega' only: added_mass then has too many entries.
    const auto p = t.find("\"omega\"");
    const auto close = t.find(']', p);
    const auto comma = t.rfind(',', close);
    t.erase(comma, close - comma);
  });
  EXPECT_NE(e.find("'added_mass'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 3 entries, got 4"), std::string::npos) << e;
}

// Fuzz finding (fuzz/fuzz_database_json): a number beyond double's range escaped as nlohmann's
// out_of_range instead of a bhydro::Error naming the file.
TEST(DatabaseJson, NumberOverflowIsAnErrorNamingTheFile) {
  const std::string e = errorOf("{\"rho\": 8.881784197001252e3485645}");
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  EXPECT_NE(e.find("number overflow"), std::string::npos) << e;
}

TEST(DatabaseJson, RejectsNonFiniteBeforeWriting) {
  HydroDatabase db = syntheticDatabase();
  db.damping[2](1, 1) = std::nan("");
  EXPECT_THROW(databaseToJsonString(db), Error);
}

namespace {
std::vector<double> readDataset(const std::string& file, const std::string& path);
}

TEST(DatabaseBemio, RoundTripToRounding) {
  const std::string dir = test::scratchDir("database_bemio");
  HydroDatabase db = syntheticDatabase();
  db.omega[0] = 0.0;  // B(0) = 0 at zero frequency: stored as 0, not 0/0
  for (auto& v : db.damping[0].reshaped()) v = 0.0;
  saveDatabase(db, dir + "/db.h5");
  const HydroDatabase back = loadDatabase(dir + "/db.h5");
  // Bit-exact: the normalised datasets (divided by rho, rho w, rho g) are read back through the
  // SI copies in /bullet_hydro/exact, which agree with them to rounding.
  expectEqual(db, back, 0.0);
  EXPECT_EQ(db.heading, back.heading);  // exact: /bullet_hydro/heading_rad

  HydroDatabase deep = syntheticDatabase(false);
  deep.depth = kInfiniteDepth;
  saveDatabase(deep, dir + "/deep.h5");
  const HydroDatabase back2 = loadDatabase(dir + "/deep.h5");
  expectEqual(deep, back2, 0.0);
  EXPECT_FALSE(back2.has_added_mass_inf);
  // WEC-Sim needs inf_freq: without A(inf) in the database the file holds the Ogilvie estimate,
  // flagged so that reading it back does not invent an A(inf).
  EXPECT_EQ(readDataset(dir + "/deep.h5", "/body1/hydro_coeffs/added_mass/inf_freq").size(), 36u);
  EXPECT_EQ(readDataset(dir + "/deep.h5", "/bullet_hydro/added_mass_inf_estimated")[0], 1.0);
  // The radiation IRF for WEC-Sim's convolution: K / rho on its own time vector.
  const auto irf_t = readDataset(dir + "/deep.h5", "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/t");
  const auto irf_k = readDataset(dir + "/deep.h5", "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/K");
  ASSERT_GT(irf_t.size(), 10u);
  ASSERT_EQ(irf_k.size(), 36 * irf_t.size());
  const RetardationKernel K = computeRetardationKernel(deep);
  EXPECT_DOUBLE_EQ(irf_k[(2 * 6 + 2) * irf_t.size() + 3], K.samples[3](2, 2) / deep.density);
  EXPECT_TRUE(back2.rao.empty());
}

namespace {

// Writes a dataset the way MATLAB's h5create/h5write does for a [N x 1] or [1 x 1] array.
void writeDataset(hid_t file, const std::string& path, std::vector<hsize_t> dims, const std::vector<double>& v) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0) << path;
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Pclose(lcpl);
}

void writeString(hid_t file, const std::string& path, const std::string& s) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, s.size());
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t d = H5Dcreate2(file, path.c_str(), t, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(t);
  H5Pclose(lcpl);
}

std::vector<double> readDataset(const std::string& file, const std::string& path) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  std::vector<double> v(H5Sget_simple_extent_npoints(s));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

// Two bodies from the synthetic one: the second a copy 30 m away, the interaction blocks a tenth
// of the body's own, every optional table (RAOs, A(0), near- and far-field drift) filled.
MultiBodyDatabase twoBodies(bool with_inf) {
  HydroDatabase one = syntheticDatabase(true);
  one.rao = one.excitation;
  one.drift_near_field.assign(one.heading.size(), std::vector<Vec6>(one.omega.size()));
  for (std::size_t h = 0; h < one.heading.size(); ++h)
    for (std::size_t w = 0; w < one.omega.size(); ++w)
      for (int k = 0; k < 6; ++k) one.drift_near_field[h][w][k] = 1e3 * std::sin(1.0 + h + 3.0 * w + 7.0 * k);
  one.drift_far_field = one.drift_near_field;
  one.mass_matrix = Mat6::Identity() * 5e4;
  MultiBodyDatabase two = MultiBodyDatabase::fromSingle(one, "a");
  two.bodies.push_back(two.bodies[0]);
  two.bodies[1].name = "b";
  two.bodies[1].reference_point += Vec3(30, 0, 0);
  auto grow = [](Eigen::MatrixXd& m) {
    Eigen::MatrixXd g(12, 12);
    g << m, 0.1 * m, 0.1 * m.transpose(), m;
    m = g;
  };
  for (auto& m : two.added_mass) grow(m);
  for (auto& m : two.damping) grow(m);
  grow(two.added_mass_inf);
  grow(two.added_mass_zero);
  two.has_added_mass_inf = with_inf;
  if (!with_inf) two.added_mass_inf.resize(0, 0);
  for (auto* t : {&two.excitation, &two.froude_krylov, &two.diffraction, &two.rao})
    for (auto& row : *t)
      for (auto& v : row) {
        Eigen::VectorXcd g(12);
        g << v, Complex(0.5, 0.25) * v;
        v = g;
      }
  for (auto* t : {&two.drift_near_field, &two.drift_far_field})
    for (auto& row : *t)
      for (auto& v : row) {
        Eigen::VectorXd g(12);
        g << v, -0.5 * v;
        v = g;
      }
  return two;
}

}  // namespace

// Several bodies in BEMIO (saveMultiBodyBemio): every body, its rows of the 12 x 12 matrices with
// the interaction blocks, its IRF K_ab rows [6][12][Nt] / rho (WEC-Sim's layout for several
// bodies), its drift, RAOs and A(0), read back bit-exact.
TEST(DatabaseBemio, SeveralBodiesRoundTripWithTheirIrfAndDrift) {
  const std::string dir = test::scratchDir("database_bemio_two");
  const MultiBodyDatabase two = twoBodies(true);
  saveMultiBodyBemio(two, dir + "/two.h5");
  const MultiBodyDatabase back = readBemio(dir + "/two.h5");
  ASSERT_EQ(back.bodyCount(), 2u);
  EXPECT_EQ(back.bodies[1].name, "b");
  for (std::size_t b = 0; b < 2; ++b) {
    SCOPED_TRACE("body " + std::to_string(b + 1));
    expectEqual(two.body(b), back.body(b), 0.0);
  }
  for (std::size_t w = 0; w < two.omega.size(); ++w) {
    EXPECT_EQ(back.added_mass[w], two.added_mass[w]);
    EXPECT_EQ(back.damping[w], two.damping[w]);
  }
  EXPECT_EQ(back.added_mass_inf, two.added_mass_inf);
  EXPECT_EQ(back.added_mass_zero, two.added_mass_zero);
  // Body 2's IRF rows: K_21 in columns 0..5, K_22 in 6..11, on the diagonal blocks' time grid.
  const auto t = readDataset(dir + "/two.h5", "/body2/hydro_coeffs/radiation_damping/impulse_response_fun/t");
  const auto k = readDataset(dir + "/two.h5", "/body2/hydro_coeffs/radiation_damping/impulse_response_fun/K");
  const auto kernels = computeCoupledRetardationKernels(two.omega, two.damping);
  const std::size_t nt = t.size();
  ASSERT_EQ(nt, kernels[1][0].samples.size());
  ASSERT_EQ(k.size(), 6 * 12 * nt);
  EXPECT_DOUBLE_EQ(t[5], 5 * kernels[1][0].dt);
  EXPECT_DOUBLE_EQ(k[(2 * 12 + 2) * nt + 3], kernels[1][0].samples[3](2, 2) / two.density);
  EXPECT_DOUBLE_EQ(k[(2 * 12 + 8) * nt + 3], kernels[1][1].samples[3](2, 2) / two.density);
  EXPECT_NE(kernels[1][0].samples[3](2, 2), 0.0);
  // The cross kernel is the kernel of the cross damping: K_21 = (2/pi) int B_21 cos(w t) dw.
  std::vector<Mat6> b21;
  for (const auto& m : two.damping) b21.push_back(m.block<6, 6>(6, 0));
  KernelOptions same_grid;
  same_grid.time_step = kernels[1][0].dt;
  same_grid.duration = kernels[1][0].duration();
  EXPECT_DOUBLE_EQ(computeRetardationKernel(two.omega, b21, same_grid).samples[3](2, 2), kernels[1][0].samples[3](2, 2));
  // Without A(inf): WEC-Sim's inf_freq holds Ogilvie's estimate per block, flagged, not read back as A(inf).
  saveMultiBodyBemio(twoBodies(false), dir + "/no_inf.h5");
  EXPECT_EQ(readDataset(dir + "/no_inf.h5", "/body2/hydro_coeffs/added_mass/inf_freq").size(), 72u);
  EXPECT_EQ(readDataset(dir + "/no_inf.h5", "/bullet_hydro/added_mass_inf_estimated")[0], 1.0);
  EXPECT_FALSE(readBemio(dir + "/no_inf.h5").has_added_mass_inf);
}

// A file in WEC-Sim's layout with hand-chosen normalised values: the reader must multiply by
// rho, rho w, rho g and conjugate (exp(+i w t) -> exp(-i w t)).
TEST(DatabaseBemio, ReadsWecSimLayoutAndConvertsConventions) {
  const std::string dir = test::scratchDir("database_bemio_wecsim");
  const std::string path = dir + "/wecsim.h5";
  const double rho = 1000.0, g = 9.81;
  const std::vector<double> w = {0.5, 1.5};
  const std::size_t nf = 2, nh = 1;
  {
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeString(f, "/bem_data/code", "WAMIT");
    writeDataset(f, "/simulation_parameters/scaled", {1, 1}, {0});
    writeDataset(f, "/simulation_parameters/rho", {1, 1}, {rho});
    writeDataset(f, "/simulation_parameters/g", {1, 1}, {g});
    writeDataset(f, "/simulation_parameters/w", {nf, 1}, w);
    writeDataset(f, "/simulation_parameters/T", {nf, 1}, {2 * kPi / w[0], 2 * kPi / w[1]});
    writeDataset(f, "/simulation_parameters/wave_dir", {1, 1}, {90.0});
    writeString(f, "/simulation_parameters/water_depth", "infinite");
    writeDataset(f, "/body1/properties/cg", {3, 1}, {0, 0, -0.5});
    writeDataset(f, "/body1/properties/cb", {3, 1}, {0, 0, -1.0});
    writeDataset(f, "/body1/properties/disp_vol", {1, 1}, {2.0});
    // [6][6][Nf]: A33/rho = 3 + w index, B33/(rho w) = 0.5, A15/rho = -0.25 at both.
    std::vector<double> a(36 * nf, 0.0), b(36 * nf, 0.0), ainf(36, 0.0), k(36, 0.0);
    for (std::size_t iw = 0; iw < nf; ++iw) {
      a[(2 * 6 + 2) * nf + iw] = 3.0 + iw;
      a[(0 * 6 + 4) * nf + iw] = -0.25;
      b[(2 * 6 + 2) * nf + iw] = 0.5;
    }
    ainf[2 * 6 + 2] = 2.5;
    k[2 * 6 + 2] = 3.14;
    writeDataset(f, "/body1/hydro_coeffs/added_mass/all", {6, 6, nf}, a);
    writeDataset(f, "/body1/hydro_coeffs/radiation_damping/all", {6, 6, nf}, b);
    writeDataset(f, "/body1/hydro_coeffs/added_mass/inf_freq", {6, 6}, ainf);
    writeDataset(f, "/body1/hydro_coeffs/linear_restoring_stiffness", {6, 6}, k);
    // [6][Nh][Nf]: heave X/(rho g) = 1.2 + 0.3 i at w0 and 0.8 - 0.1 i at w1 (exp(+i w t)).
    std::vector<double> re(6 * nh * nf, 0.0), im(6 * nh * nf, 0.0), nan(6 * nh * nf, std::nan(""));
    re[2 * nf + 0] = 1.2;
    im[2 * nf + 0] = 0.3;
    re[2 * nf + 1] = 0.8;
    im[2 * nf + 1] = -0.1;
    writeDataset(f, "/body1/hydro_coeffs/excitation/re", {6, nh, nf}, re);
    writeDataset(f, "/body1/hydro_coeffs/excitation/im", {6, nh, nf}, im);
    // WEC-Sim's readNEMOH fills a missing scattering part with NaN: read as absent.
    writeDataset(f, "/body1/hydro_coeffs/excitation/scattering/re", {6, nh, nf}, nan);
    writeDataset(f, "/body1/hydro_coeffs/excitation/scattering/im", {6, nh, nf}, nan);
    H5Fclose(f);
  }
  const HydroDatabase db = loadDatabase(path);
  EXPECT_TRUE(std::isinf(db.depth));
  ASSERT_EQ(db.omega.size(), 2u);
  EXPECT_DOUBLE_EQ(db.heading[0], kPi / 2);
  EXPECT_DOUBLE_EQ(db.added_mass[0](2, 2), 3.0 * rho);
  EXPECT_DOUBLE_EQ(db.added_mass[1](2, 2), 4.0 * rho);
  EXPECT_DOUBLE_EQ(db.added_mass[1](0, 4), -0.25 * rho);
  EXPECT_DOUBLE_EQ(db.damping[0](2, 2), 0.5 * rho * 0.5);
  EXPECT_DOUBLE_EQ(db.damping[1](2, 2), 0.5 * rho * 1.5);
  EXPECT_TRUE(db.has_added_mass_inf);
  EXPECT_DOUBLE_EQ(db.added_mass_inf(2, 2), 2.5 * rho);
  EXPECT_DOUBLE_EQ(db.hydrostatic_stiffness(2, 2), 3.14 * rho * g);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][2].real(), 1.2 * rho * g);
  EXPECT_DOUBLE_EQ(db.excitation[0][0][2].imag(), -0.3 * rho * g);  // conjugated
  EXPECT_DOUBLE_EQ(db.excitation[0][1][2].imag(), 0.1 * rho * g);
  EXPECT_TRUE(db.diffraction.empty());
  EXPECT_DOUBLE_EQ(db.reference_point.z(), -0.5);
  EXPECT_DOUBLE_EQ(db.volume, 2.0);
}

// What our writer puts in the standard datasets, read back with the bare C API.
TEST(DatabaseBemio, WriterNormalisesAndConjugates) {
  const std::string dir = test::scratchDir("database_bemio_writer");
  const HydroDatabase db = syntheticDatabase();
  saveDatabaseBemio(db, dir + "/db.h5");
  const std::size_t nf = db.omega.size(), nh = db.heading.size();
  const auto a = readDataset(dir + "/db.h5", "/body1/hydro_coeffs/added_mass/all");
  const auto b = readDataset(dir + "/db.h5", "/body1/hydro_coeffs/radiation_damping/all");
  const auto im = readDataset(dir + "/db.h5", "/body1/hydro_coeffs/excitation/im");
  const auto ph = readDataset(dir + "/db.h5", "/body1/hydro_coeffs/excitation/phase");
  const auto dir_deg = readDataset(dir + "/db.h5", "/simulation_parameters/wave_dir");
  ASSERT_EQ(a.size(), 36 * nf);
  // A(1,4) at w index 2: [i][j][w].
  EXPECT_DOUBLE_EQ(a[(1 * 6 + 4) * nf + 2], db.added_mass[2](1, 4) / db.density);
  EXPECT_DOUBLE_EQ(b[(3 * 6 + 0) * nf + 1], db.damping[1](3, 0) / (db.density * db.omega[1]));
  // excitation [k][h][w], conjugate.
  const Complex x = db.excitation[2][3][4];
  EXPECT_DOUBLE_EQ(im[(4 * nh + 2) * nf + 3], -x.imag() / (db.density * db.gravity));
  EXPECT_NEAR(ph[(4 * nh + 2) * nf + 3], -std::arg(x), 1e-14);
  EXPECT_DOUBLE_EQ(dir_deg[1], 45.0);

  // Another program edits a standard dataset (doubles the added mass, turns wave_dir): the SI
  // copy in /bullet_hydro no longer agrees and the edited values win.
  {
    std::vector<double> doubled = a;
    for (double& x : doubled) x *= 2;
    std::vector<double> dirs = dir_deg;
    dirs[1] = 50.0;
    hid_t f = H5Fopen((dir + "/db.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, "/body1/hydro_coeffs/added_mass/all", H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, doubled.data());
    H5Dclose(d);
    d = H5Dopen2(f, "/simulation_parameters/wave_dir", H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, dirs.data());
    H5Dclose(d);
    H5Fclose(f);
  }
  const HydroDatabase edited = loadDatabase(dir + "/db.h5");
  EXPECT_TRUE(close(edited.added_mass[2](1, 4), 2 * db.added_mass[2](1, 4), 2.0));
  EXPECT_EQ(edited.damping[1](3, 0), db.damping[1](3, 0));  // untouched: still exact
  EXPECT_DOUBLE_EQ(edited.heading[1], 50.0 * kPi / 180.0);
}

// fuzz/fuzz_database_bemio: a corrupt dataspace claimed up to 6e17 values and the reader
// allocated for all of them (h5_util.cpp). A dataset that claims more than 10^8 values is
// refused before any allocation; here 2e8, declared but never written (a file of a few KB).
TEST(DatabaseBemio, DatasetClaimingTooManyValuesIsRefusedBeforeAllocating) {
  const std::string path = test::scratchDir("database_bemio_huge_dataspace") + "/huge.h5";
  {
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t group = H5Gcreate2(f, "/simulation_parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[1] = {200000000};
    hid_t space = H5Screate_simple(1, dims, nullptr);
    hid_t d = H5Dcreate2(f, "/simulation_parameters/rho", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(d);
    H5Sclose(space);
    H5Gclose(group);
    H5Fclose(f);
  }
  const std::string m = test::errorOf([&] { loadDatabaseBemio(path); });
  EXPECT_NE(m.find("huge.h5"), std::string::npos) << m;
  EXPECT_NE(m.find("/simulation_parameters/rho"), std::string::npos) << m;
  EXPECT_NE(m.find("claims 200000000 values, more than the limit of 100000000"), std::string::npos) << m;
}

TEST(DatabaseBemio, ErrorsNameFileAndDataset) {
  const std::string dir = test::scratchDir("database_bemio_errors");
  const std::string path = dir + "/partial.h5";
  {
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeDataset(f, "/simulation_parameters/rho", {1}, {1000});
    writeDataset(f, "/simulation_parameters/g", {1}, {9.81});
    writeDataset(f, "/simulation_parameters/w", {2}, {1, 2});
    writeDataset(f, "/simulation_parameters/wave_dir", {1}, {0});
    writeDataset(f, "/body1/hydro_coeffs/added_mass/all", {6, 6, 3}, std::vector<double>(108, 0.0));
    H5Fclose(f);
  }
  try {
    loadDatabase(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("partial.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("/body1/hydro_coeffs/added_mass/all"), std::string::npos) << m;
  }
  test::writeFile(dir + "/not.h5", "plain text");
  EXPECT_THROW(loadDatabase(dir + "/not.h5"), Error);
  EXPECT_THROW(loadDatabase(dir + "/missing.json"), Error);
  EXPECT_THROW(saveDatabase(syntheticDatabase(), dir + "/x.txt"), Error);
}
