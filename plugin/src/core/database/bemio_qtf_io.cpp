// The difference-frequency QTF in a WEC-Sim BEMIO HDF5 file (qtf_io.h; docs/file-formats.md,
// "QTF in BEMIO"). The layout is the one WEC-Sim's writeBEMIOH5.m writes from hydro.QTFs and its
// body class reads back (bodyClass.m, the QTF part of irrExcitation/hydroForcePre), for body 1:
//   /body1/hydro_coeffs/excitation/QTF1/Diff<d>/{PER_i, BETA_i, BETA_j} [N]  (s, deg, deg)
//   /body1/hydro_coeffs/excitation/QTF1/Diff<d>/{Re_F_ij, Im_F_ij, PHS_F_ij} [N*N]
// d = 1..6 the dof, the N x N matrix flattened column by column (MATLAB's F(:): entry (i, j) at
// i + N j, which reshape(F_ij, N, N) restores), the values dimensional (N/m^2, N m/m^2), as
// WEC-Sim's readWAMIT (triToFullMatrix.m) fills them from a .12d file: rho g L^k times the
// conjugate of WAMIT's value, which is our exp(-i w t) T (qtf_io.h), so they are written as they
// are. WEC-Sim holds one wave direction: the first heading goes there. Sum<d> (the
// sum-frequency QTF, which bullet-hydro does not compute) is written as zeros so that WEC-Sim's
// reader finds it and adds no sum-frequency force. The exact table of every heading is kept in
// /bullet_hydro/qtf/{omega, heading_rad, reference_point, density, gravity, re, im [H][N][N][6]},
// which this reader prefers; files from WEC-Sim are read from the Diff groups.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "bhydro/error.h"
#include "bhydro/qtf_io.h"
#include "h5_util.h"

namespace bhydro {
namespace {

const std::string kQtfGroup = "/body1/hydro_coeffs/excitation/QTF1";
const std::string kExact = "/bullet_hydro/qtf";

}  // namespace

void saveDifferenceQtfBemio(const DifferenceQtf& q, const std::string& path) {
  q.validate();
  const std::size_t n = q.omega.size(), nh = q.heading.size();
  // Into the database's BEMIO file when there is one, else a new file of the QTF alone.
  bool append = false;
  if (h5::isHdf5File(path)) append = h5::File(path, h5::File::Mode::kRead).exists("/body1/hydro_coeffs/added_mass");
  h5::File f(path, append ? h5::File::Mode::kAppend : h5::File::Mode::kCreate);
  if (f.exists(kQtfGroup) || f.exists(kExact)) f.fail(kQtfGroup, "the database file holds a QTF already");
  if (!append) {
    f.writeDoubles("/simulation_parameters/w", {n}, q.omega.data(), "Wave frequencies", "rad/s");
    f.writeDoubles("/simulation_parameters/rho", {1}, &q.density, "Water density", "kg/m^3");
    f.writeDoubles("/simulation_parameters/g", {1}, &q.gravity, "Gravitational acceleration", "m/s^2");
  }
  std::vector<double> period(n), beta(n, q.heading[0] * 180.0 / kPi);
  for (std::size_t i = 0; i < n; ++i) period[i] = 2.0 * kPi / q.omega[i];
  const std::vector<double> zeros(n * n, 0.0);
  std::vector<double> re(n * n), im(n * n), phase(n * n);
  for (int d = 0; d < 6; ++d) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const Complex t = q.values[0][i][j][d];
        re[i + n * j] = t.real();
        im[i + n * j] = t.imag();
        phase[i + n * j] = std::arg(t) * 180.0 / kPi;
      }
    for (const char* kind : {"Diff", "Sum"}) {
      const bool diff = kind[0] == 'D';
      const std::string g = kQtfGroup + "/" + kind + std::to_string(d + 1);
      f.writeDoubles(g + "/PER_i", {n}, period.data(), "Periodic Time of QTF", "s");
      f.writeDoubles(g + "/BETA_i", {n}, beta.data(), "ith Wave direction", "deg");
      f.writeDoubles(g + "/BETA_j", {n}, beta.data(), "jth Wave direction", "deg");
      f.writeDoubles(g + "/PHS_F_ij", {n * n}, (diff ? phase : zeros).data(), "Phase of QTF", "deg");
      f.writeDoubles(g + "/Re_F_ij", {n * n}, (diff ? re : zeros).data(),
                     diff ? "Real component of QTF Coeffcients" : "Not computed by bullet-hydro (zero)",
                     d < 3 ? "N/m^2" : "N m/m^2");
      f.writeDoubles(g + "/Im_F_ij", {n * n}, (diff ? im : zeros).data(),
                     diff ? "Imaginary component of QTF Coeffcients" : "Not computed by bullet-hydro (zero)",
                     d < 3 ? "N/m^2" : "N m/m^2");
    }
  }
  // The exact table, every heading: [H][N][N][6], SI, exp(-i w t).
  std::vector<double> all_re(nh * n * n * 6), all_im(all_re.size());
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (int d = 0; d < 6; ++d) {
          const std::size_t k = ((h * n + i) * n + j) * 6 + std::size_t(d);
          all_re[k] = q.values[h][i][j][d].real();
          all_im[k] = q.values[h][i][j][d].imag();
        }
  f.writeDoubles(kExact + "/omega", {n}, q.omega.data(), "Frequencies of the QTF", "rad/s");
  f.writeDoubles(kExact + "/heading_rad", {nh}, q.heading.data(), "Wave headings", "rad");
  f.writeDoubles(kExact + "/reference_point", {3}, q.reference_point.data(), "Moments about", "m");
  f.writeDoubles(kExact + "/density", {1}, &q.density, "Water density", "kg/m^3");
  f.writeDoubles(kExact + "/gravity", {1}, &q.gravity, "Gravitational acceleration", "m/s^2");
  f.writeDoubles(kExact + "/re", {nh, n, n, 6}, all_re.data(), "Difference-frequency QTF, real part, exp(-i w t)");
  f.writeDoubles(kExact + "/im", {nh, n, n, 6}, all_im.data(), "Difference-frequency QTF, imaginary part, exp(-i w t)");
}

DifferenceQtf loadDifferenceQtfBemio(const std::string& path) {
  const h5::File f(path, h5::File::Mode::kRead);
  if (f.exists(kExact + "/re")) {
    const std::vector<double> omega = f.readDoubles(kExact + "/omega"), heading = f.readDoubles(kExact + "/heading_rad");
    const std::size_t n = omega.size(), nh = heading.size();
    DifferenceQtf q = emptyDifferenceQtf(omega, heading);
    q.source = path;
    const std::vector<double> ref = f.readDoubles(kExact + "/reference_point", 3);
    q.reference_point = Vec3(ref[0], ref[1], ref[2]);
    q.density = f.readScalar(kExact + "/density");
    q.gravity = f.readScalar(kExact + "/gravity");
    const std::vector<double> re = f.readDoubles(kExact + "/re", nh * n * n * 6), im = f.readDoubles(kExact + "/im", nh * n * n * 6);
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          for (int d = 0; d < 6; ++d) {
            const std::size_t k = ((h * n + i) * n + j) * 6 + std::size_t(d);
            q.values[h][i][j][d] = Complex(re[k], im[k]);
          }
    q.validate();
    return q;
  }
  if (!f.exists(kQtfGroup + "/Diff1/Re_F_ij"))
    throw Error("BEMIO file '" + path + "': no difference-frequency QTF (" + kQtfGroup + "/Diff1 or " + kExact + ")");
  // WEC-Sim's layout: one heading, the frequencies from the periods (in any order: sorted here).
  const std::vector<double> period = f.readDoubles(kQtfGroup + "/Diff1/PER_i");
  const std::size_t n = period.size();
  const std::vector<double> beta = f.readDoubles(kQtfGroup + "/Diff1/BETA_i", n);
  std::vector<double> omega(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(period[i] > 0.0) || !std::isfinite(period[i]))
      f.fail(kQtfGroup + "/Diff1/PER_i", "period " + std::to_string(i) + " is " + std::to_string(period[i]) + " s");
    omega[i] = 2.0 * kPi / period[i];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return omega[a] < omega[b]; });
  std::vector<double> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = omega[order[i]];
  DifferenceQtf q = emptyDifferenceQtf(sorted, {beta.empty() ? 0.0 : beta[0] * kPi / 180.0});
  q.source = path;
  if (f.exists("/simulation_parameters/rho")) q.density = f.readScalar("/simulation_parameters/rho");
  if (f.exists("/simulation_parameters/g")) q.gravity = f.readScalar("/simulation_parameters/g");
  if (f.exists("/body1/properties/cg")) {
    const std::vector<double> cg = f.readDoubles("/body1/properties/cg", 3);
    q.reference_point = Vec3(cg[0], cg[1], cg[2]);
  }
  for (int d = 0; d < 6; ++d) {
    const std::string g = kQtfGroup + "/Diff" + std::to_string(d + 1);
    const std::vector<double> re = f.readDoubles(g + "/Re_F_ij", n * n), im = f.readDoubles(g + "/Im_F_ij", n * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = order[i] + n * order[j];
        q.values[0][i][j][d] = Complex(re[k], im[k]);
      }
  }
  q.validate();
  return q;
}

}  // namespace bhydro
