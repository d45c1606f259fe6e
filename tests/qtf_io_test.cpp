// Difference-frequency QTF files (plugin/src/core/database/qtf_io.cpp): JSON, WAMIT .12d and
// NEMOH OUT_QTFM_N.dat written and read back; malformed files give errors naming the file, the
// line and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/qtf_io.h"

namespace bhydro {
namespace {

// A Hermitian QTF with every dof and two headings: T_ij = (a_d + b_d (w_i + w_j)) e^{i c_d (w_i - w_j)}.
DifferenceQtf sampleQtf() {
  DifferenceQtf q = emptyDifferenceQtf({0.4, 0.6, 0.85, 1.1}, {0.0, 30.0 * kPi / 180.0});
  q.source = "sample";
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < 4; ++j)
        for (int d = 0; d < 6; ++d) {
          const double wi = q.omega[i], wj = q.omega[j];
          const double mag = (1000.0 + 300.0 * d + 50.0 * h) * (1.0 + 0.5 * (wi + wj)) * (d >= 3 ? 10.0 : 1.0);
          q.values[h][i][j][d] = std::polar(mag, (0.7 + 0.2 * d - 0.3 * h) * (wi - wj));
        }
  q.validate();
  return q;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bhydro_qtf_io_" + name)).string();
}

void expectSameQtf(const DifferenceQtf& a, const DifferenceQtf& b, double rel) {
  ASSERT_EQ(a.omega.size(), b.omega.size());
  ASSERT_EQ(a.heading.size(), b.heading.size());
  for (std::size_t i = 0; i < a.omega.size(); ++i) EXPECT_NEAR(a.omega[i], b.omega[i], 1e-8 * a.omega[i]);
  for (std::size_t h = 0; h < a.heading.size(); ++h) EXPECT_NEAR(a.heading[h], b.heading[h], 1e-8);
  for (std::size_t h = 0; h < a.heading.size(); ++h)
    for (std::size_t i = 0; i < a.omega.size(); ++i)
      for (std::size_t j = 0; j < a.omega.size(); ++j)
        for (int d = 0; d < 6; ++d)
          EXPECT_LT(std::abs(a.values[h][i][j][d] - b.values[h][i][j][d]), rel * std::abs(a.values[h][i][j][d]))
              << h << " " << i << " " << j << " " << d;
}

TEST(QtfIoTest, JsonRoundTrip) {
  DifferenceQtf q = sampleQtf();
  q.reference_point = Vec3(0.5, -0.2, -1.0);
  const std::string path = tempPath("round.json");
  saveDifferenceQtf(q, path);
  const DifferenceQtf back = loadDifferenceQtf(path);
  expectSameQtf(q, back, 1e-12);
  EXPECT_EQ(back.reference_point, q.reference_point);
  std::remove(path.c_str());
}

TEST(QtfIoTest, Wamit12dRoundTripWithItsNondimensionalisation) {
  const DifferenceQtf q = sampleQtf();
  const std::string path = tempPath("round.12d");
  Wamit12dOptions o;
  o.ulen = 2.0;
  saveWamit12d(q, path, o);
  expectSameQtf(q, loadWamit12d(path, o), 1e-8);
  // The file holds T / (rho g L^k) in WAMIT's exp(+i w t): the conjugate. First row: PER_i = PER_j
  // = 2 pi / 0.4, heading 0, dof 1, the diagonal (real).
  std::ifstream in(path);
  double per1, per2, b1, b2, dof, mod, pha, re, im;
  in >> per1 >> per2 >> b1 >> b2 >> dof >> mod >> pha >> re >> im;
  EXPECT_NEAR(per1, 2 * kPi / 0.4, 1e-8);
  EXPECT_NEAR(re, q.values[0][0][0][0].real() / (kDefaultDensity * kDefaultGravity * 2.0), 1e-8 * std::abs(re));
  in >> per1 >> per2 >> b1 >> b2 >> dof >> mod >> pha >> re >> im;  // dof 2 of the same pair
  EXPECT_EQ(dof, 2.0);
  // Read with another ULEN: forces scale with L, moments with L^2.
  o.ulen = 1.0;
  const DifferenceQtf other = loadWamit12d(path, o);
  EXPECT_NEAR(std::abs(other.values[0][1][2][0]), std::abs(q.values[0][1][2][0]) / 2.0, 1e-8 * std::abs(q.values[0][1][2][0]));
  EXPECT_NEAR(std::abs(other.values[0][1][2][4]), std::abs(q.values[0][1][2][4]) / 4.0, 1e-8 * std::abs(q.values[0][1][2][4]));
  EXPECT_NEAR(std::arg(other.values[0][1][2][0]), std::arg(q.values[0][1][2][0]), 1e-9);
  std::remove(path.c_str());
}

TEST(QtfIoTest, NemohRoundTripFromTheLowerTriangle) {
  const DifferenceQtf q = sampleQtf();
  const std::string path = tempPath("OUT_QTFM_N.dat");
  saveNemohQtf(q, path);
  // The file lists w1 >= w2 only: 2 headings x 6 dofs x 10 pairs, plus its header.
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1 + 2 * 6 * 10);
  expectSameQtf(q, loadDifferenceQtf(path), 1e-8);
  std::remove(path.c_str());
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

void expectErrorNaming(const std::string& path, const std::string& text, const std::vector<std::string>& parts) {
  writeFile(path, text);
  try {
    loadDifferenceQtf(path);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const Error& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " lacks " << p;
  }
  std::remove(path.c_str());
}

TEST(QtfIoTest, MalformedFilesNameTheFileTheLineAndTheValue) {
  const std::string wamit = tempPath("bad.12d");
  // A row one number short.
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n10.0 10.0 0.0 0.0 2 2.0 0.0 2.0\n",
                    {wamit, "line 2", "found 8"});
  // A word among the numbers.
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n10.0 abc 0.0 0.0 2 2.0 0.0 2.0 0.0\n", {"line 2", "abc"});
  // dof 7.
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 7 2.0 0.0 2.0 0.0\n", {"line 1", "dof", "7"});
  // Mod that is not |Re + i Im| (a shifted column).
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 1 5.0 0.0 2.0 0.0\n", {"line 1", "Mod 5"});
  // A negative period.
  expectErrorNaming(wamit, "-10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n", {"line 1", "-10"});
  // A pair missing (and its mirror).
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n5.0 5.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n",
                    {wamit, "no value", "dof 1"});
  // A pair given twice.
  expectErrorNaming(wamit, "10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n",
                    {"line 2", "repeats", "line 1"});
  // Not Hermitian: T(w1, w2) and T(w2, w1) both given, not conjugates.
  expectErrorNaming(wamit,
                    "10.0 10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n5.0 5.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n"
                    "10.0 5.0 0.0 0.0 1 1.0 0.0 1.0 0.0\n5.0 10.0 0.0 0.0 1 3.0 0.0 3.0 0.0\n",
                    {wamit, "conj"});
  const std::string nemoh = tempPath("bad_QTFM.dat");
  expectErrorNaming(nemoh, "w1 w2 beta1 beta2 DOF MOD PHASE Re Im\n0.5 0.5 0.0 0.0 1 2.0 0.0 2.0 0.0\nnot a row\n",
                    {nemoh, "line 3", "not a row"});
  expectErrorNaming(tempPath("bad.txt"), "", {"unknown extension"});
}

}  // namespace
}  // namespace bhydro
