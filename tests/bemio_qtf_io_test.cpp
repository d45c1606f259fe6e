// The difference-frequency QTF in WEC-Sim's BEMIO HDF5 layout (plugin/src/core/database/
// bemio_qtf_io.cpp): written into the database's file and read back, the Diff groups laid out as
// WEC-Sim's body class reads them (N*N values, column-major, dimensional), a WEC-Sim file without
// bullet-hydro's exact copy read from those groups, and malformed files refused by name.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "bhydro/bem_qtf.h"
#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/qtf_io.h"

namespace bhydro {
namespace {

std::string h5Path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bhydro_bemio_qtf_" + name + ".h5")).string();
}

// A random Hermitian QTF (real diagonal) of 5 frequencies and 2 headings.
DifferenceQtf randomQtf() {
  DifferenceQtf q = emptyDifferenceQtf({0.5, 0.7, 0.9, 1.2, 1.6}, {0.0, 0.4});
  q.source = "random";
  q.reference_point = Vec3(0.1, 0.0, -0.4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (auto& table : q.values)
    for (std::size_t i = 0; i < table.size(); ++i)
      for (std::size_t j = i; j < table.size(); ++j) {
        for (int d = 0; d < 6; ++d) table[i][j][d] = Complex(u(rng), i == j ? 0.0 : u(rng));
        table[j][i] = table[i][j].conjugate();
      }
  return q;
}

// A dataset of doubles read with the C API (what WEC-Sim's h5read sees), its dimensions too.
std::vector<double> readRaw(const std::string& path, const std::string& name, std::vector<hsize_t>& dims) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  const hid_t s = H5Dget_space(d);
  dims.assign(std::size_t(H5Sget_simple_extent_ndims(s)), 0);
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

void removeObject(const std::string& path, const std::string& name) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(f, name.c_str(), H5P_DEFAULT), 0) << name;
  H5Fclose(f);
}

void expectSame(const DifferenceQtf& a, const DifferenceQtf& b, std::size_t headings, double tol) {
  ASSERT_EQ(a.omega.size(), b.omega.size());
  ASSERT_EQ(b.heading.size(), headings);
  for (std::size_t i = 0; i < a.omega.size(); ++i) EXPECT_NEAR(a.omega[i], b.omega[i], 1e-12 * a.omega[i]);
  for (std::size_t h = 0; h < headings; ++h) {
    EXPECT_NEAR(a.heading[h], b.heading[h], 1e-12);
    for (std::size_t i = 0; i < a.omega.size(); ++i)
      for (std::size_t j = 0; j < a.omega.size(); ++j)
        EXPECT_LE((a.values[h][i][j] - b.values[h][i][j]).cwiseAbs().maxCoeff(), tol) << h << " " << i << " " << j;
  }
}

}  // namespace

// A QTF-only file: every heading back exactly from /bullet_hydro/qtf; WEC-Sim's Diff groups hold
// the first heading as N*N column-major dimensional values with the periods and the direction in
// degrees, Sum groups zero; without the exact copy the reader takes the Diff groups.
TEST(BemioQtfIoTest, RoundTripAndWecSimLayout) {
  const DifferenceQtf q = randomQtf();
  const std::string path = h5Path("alone");
  std::remove(path.c_str());
  saveDifferenceQtf(q, path);
  const DifferenceQtf back = loadDifferenceQtf(path);
  expectSame(q, back, 2, 0.0);
  EXPECT_EQ(back.reference_point, q.reference_point);

  const std::size_t n = q.omega.size();
  std::vector<hsize_t> dims;
  const std::string g = "/body1/hydro_coeffs/excitation/QTF1/";
  const std::vector<double> per = readRaw(path, g + "Diff1/PER_i", dims);
  ASSERT_EQ(dims, std::vector<hsize_t>{n});
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(per[i], 2.0 * kPi / q.omega[i], 1e-12);
  for (int d = 0; d < 6; ++d) {
    const std::string diff = g + "Diff" + std::to_string(d + 1) + "/";
    const std::vector<double> re = readRaw(path, diff + "Re_F_ij", dims);
    ASSERT_EQ(dims, std::vector<hsize_t>{n * n});
    const std::vector<double> im = readRaw(path, diff + "Im_F_ij", dims);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        EXPECT_EQ(re[i + n * j], q.values[0][i][j][d].real());
        EXPECT_EQ(im[i + n * j], q.values[0][i][j][d].imag());
      }
    for (double v : readRaw(path, g + "Sum" + std::to_string(d + 1) + "/Re_F_ij", dims)) EXPECT_EQ(v, 0.0);
  }
  EXPECT_EQ(readRaw(path, g + "Diff3/BETA_i", dims)[0], 0.0);

  removeObject(path, "/bullet_hydro/qtf");
  const DifferenceQtf wecsim = loadDifferenceQtf(path);
  expectSame(q, wecsim, 1, 1e-9);
  std::remove(path.c_str());
}

// bhydro bem --out F.h5 --qtf F.h5: the database and the QTF of the same solves in one BEMIO file;
// the database still reads, the QTF's diagonal is the database's near-field drift; a second QTF
// into the same database file is refused.
TEST(BemioQtfIoTest, QtfAddedToTheDatabaseFile) {
  bem::BemOptions o;
  o.omega = {2.6, 3.1, 3.7};
  o.heading = {0.0};
  o.compute_limits = false;
  o.progress = false;
  DifferenceQtf q;
  const HydroDatabase db = bem::solveHydroDatabaseWithQtf(makeSphere(1.0, 8, 16), o, q);
  const std::string path = h5Path("database");
  saveDatabase(db, path);
  saveDifferenceQtf(q, path);
  const HydroDatabase db_back = loadDatabase(path);
  ASSERT_EQ(db_back.omega.size(), 3u);
  const DifferenceQtf back = loadDifferenceQtf(path);
  expectSame(q, back, 1, 0.0);
  for (std::size_t w = 0; w < 3; ++w)
    for (int d = 0; d < 6; ++d)
      EXPECT_NEAR(back.values[0][w][w][d].real(), db_back.drift_near_field[0][w][d],
                  1e-9 * (1.0 + std::abs(db.drift_near_field[0][w][d])));
  EXPECT_THROW(saveDifferenceQtf(q, path), Error);
  std::remove(path.c_str());
}

// A database file without a QTF, and Diff groups of the wrong size, give errors naming the file.
TEST(BemioQtfIoTest, MalformedFilesAreRefused) {
  const DifferenceQtf q = randomQtf();
  const std::string path = h5Path("bad");
  std::remove(path.c_str());
  saveDifferenceQtf(q, path);
  removeObject(path, "/bullet_hydro/qtf");
  removeObject(path, "/body1/hydro_coeffs/excitation/QTF1/Diff4/Im_F_ij");
  try {
    (void)loadDifferenceQtf(path);
    ADD_FAILURE() << "a missing Im_F_ij was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Diff4/Im_F_ij"), std::string::npos) << e.what();
  }
  removeObject(path, "/body1/hydro_coeffs/excitation/QTF1");
  try {
    (void)loadDifferenceQtf(path);
    ADD_FAILURE() << "a file without a QTF was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no difference-frequency QTF"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace bhydro
