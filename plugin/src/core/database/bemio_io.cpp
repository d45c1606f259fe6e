// WEC-Sim BEMIO HDF5 (docs/file-formats.md#bemio-hdf5).
// Layout as written by WEC-Sim's writeBEMIOH5.m and the Python bemio write_hdf5 (C order):
//   /simulation_parameters/{w [Nf], T [Nf], wave_dir [Nh] (deg), rho, g, water_depth, scaled}
//   /body1/properties/{name, body_number, cg [3], cb [3], disp_vol, dof, dof_start, dof_end}
//   /body1/hydro_coeffs/added_mass/{all [6][6][Nf], inf_freq [6][6]}          / rho
//   /body1/hydro_coeffs/radiation_damping/all [6][6][Nf]                       / (rho w)
//   /body1/hydro_coeffs/radiation_damping/impulse_response_fun/{K [6][6][Nt], t, w}  K / rho
//   /body1/hydro_coeffs/excitation/{re,im,mag,phase} [6][Nh][Nf]               / (rho g)
//   /body1/hydro_coeffs/excitation/{froude-krylov,scattering}/{re,im,mag,phase} / (rho g)
//   /body1/hydro_coeffs/linear_restoring_stiffness [6][6]                      / (rho g)
//   /body1/hydro_coeffs/mean_drift/{momentum_conservation,pressure_integration}/val [6][Nh][Nf] / (rho g)
// BEMIO keeps WAMIT's time factor exp(+i w t) (WEC-Sim's readNEMOH negates NEMOH's phases,
// normalizeBEM.m divides by rho, rho w, rho g), so complex values are conjugated here.
// `scaled` = 0 means normalised as above (what WEC-Sim writes); 1 means already dimensional.
// What BEMIO cannot hold goes in /bullet_hydro (ignored by WEC-Sim): heading_rad (exact),
// reference_point, added_mass_zero, mass_matrix, rao/{re,im} (SI, exp(-i w t)).
#include <cmath>
#include <functional>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/memory_readers.h"
#include "isolated_read.h"
#include "bhydro/radiation_kernel.h"
#include "h5_util.h"

namespace bhydro {
namespace {

const std::string kHc = "/body1/hydro_coeffs";

// [6][6][Nf] with scale per frequency.
std::vector<double> packMatrices(const std::vector<Mat6>& m, const std::vector<double>& scale) {
  const std::size_t nf = m.size();
  std::vector<double> out(36 * nf);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (std::size_t w = 0; w < nf; ++w) out[(i * 6 + j) * nf + w] = scale[w] == 0.0 ? 0.0 : m[w](i, j) / scale[w];
  return out;
}

std::vector<double> packMat6(const Mat6& m, double scale) {
  std::vector<double> out(36);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out[i * 6 + j] = m(i, j) / scale;
  return out;
}

// [6][Nh][Nf] from [h][w][dof]; part 0 = re, 1 = im (of the conjugate if conj).
template <typename Table, typename Get>
std::vector<double> packTable(const Table& t, std::size_t nh, std::size_t nf, double scale, Get get) {
  std::vector<double> out(6 * nh * nf);
  for (int k = 0; k < 6; ++k)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nf; ++w) out[(k * nh + h) * nf + w] = get(t[h][w][k]) / scale;
  return out;
}

// The exact SI copy of a normalised dataset (see loadDatabaseBemio): /bullet_hydro/exact<path>.
void writeExact(h5::File& f, const std::string& ds, const std::vector<hsize_t>& dims, const std::vector<double>& si) {
  f.writeDoubles("/bullet_hydro/exact" + ds, dims, si.data(), "SI value of " + ds + " before normalisation");
}

void writeComplex(h5::File& f, const std::string& group, const std::vector<std::vector<CVec6>>& t, std::size_t nh,
                  std::size_t nf, double scale, const std::string& what) {
  const std::vector<hsize_t> dims = {6, nh, nf};
  // exp(-i w t) -> exp(+i w t): the conjugate.
  const auto re = packTable(t, nh, nf, scale, [](const Complex& c) { return c.real(); });
  const auto im = packTable(t, nh, nf, scale, [](const Complex& c) { return -c.imag(); });
  writeExact(f, group + "/re", dims, packTable(t, nh, nf, 1.0, [](const Complex& c) { return c.real(); }));
  writeExact(f, group + "/im", dims, packTable(t, nh, nf, 1.0, [](const Complex& c) { return -c.imag(); }));
  std::vector<double> mag(re.size()), ph(re.size());
  for (std::size_t i = 0; i < re.size(); ++i) {
    mag[i] = std::hypot(re[i], im[i]);
    ph[i] = std::atan2(im[i], re[i]);
  }
  f.writeDoubles(group + "/re", dims, re.data(), "Real component of " + what + " (normalized by rho*g)", "N");
  f.writeDoubles(group + "/im", dims, im.data(), "Imaginary component of " + what + " (normalized by rho*g)", "N");
  f.writeDoubles(group + "/mag", dims, mag.data(), "Magnitude of " + what + " (normalized by rho*g)", "N");
  f.writeDoubles(group + "/phase", dims, ph.data(), "Phase angle of " + what, "rad");
}

// /bem_data/code and /simulation_parameters (scaled = 0: the coefficients are normalised).
void writeSimulationParameters(h5::File& f, double rho, double g, double depth, const std::vector<double>& omega,
                               const std::vector<double>& heading) {
  const std::size_t nf = omega.size(), nh = heading.size();
  f.writeString("/bem_data/code", "bullet-hydro");
  const double zero = 0.0;
  f.writeDoubles("/simulation_parameters/scaled", {1}, &zero);
  f.writeDoubles("/simulation_parameters/g", {1}, &g, "Gravitational acceleration", "m/s^2");
  f.writeDoubles("/simulation_parameters/rho", {1}, &rho, "Water density", "kg/m^3");
  std::vector<double> periods(nf), deg(nh);
  for (std::size_t w = 0; w < nf; ++w) periods[w] = omega[w] > 0 ? 2 * kPi / omega[w] : INFINITY;
  for (std::size_t h = 0; h < nh; ++h) deg[h] = heading[h] * 180.0 / kPi;
  f.writeDoubles("/simulation_parameters/T", {nf}, periods.data(), "Wave periods", "s");
  f.writeDoubles("/simulation_parameters/w", {nf}, omega.data(), "Wave frequencies", "rad/s");
  if (std::isinf(depth)) f.writeString("/simulation_parameters/water_depth", "infinite");
  else f.writeDoubles("/simulation_parameters/water_depth", {1}, &depth, "Water depth", "m");
  f.writeDoubles("/simulation_parameters/wave_dir", {nh}, deg.data(), "Wave direction", "deg");
}

// Body b's six entries (from 6 b) of each [h][w] 6B-long vector of a multi-body table.
template <typename Six, typename Table>
std::vector<std::vector<Six>> bodyRows(const Table& t, Eigen::Index from) {
  std::vector<std::vector<Six>> out(t.size());
  for (std::size_t h = 0; h < t.size(); ++h)
    for (const auto& v : t[h]) out[h].push_back(v.template segment<6>(from));
  return out;
}

struct BodyBlock {
  std::size_t rows = 6;  // dof of body1
  std::size_t cols = 6;  // all dofs in the file (6 x bodies)
};

}  // namespace

void saveDatabaseBemio(const HydroDatabase& db, const std::string& path) {
  db.validate();
  h5::File f(path, h5::File::Mode::kCreate);
  const std::size_t nf = db.omega.size(), nh = db.heading.size();
  const double rho = db.density, g = db.gravity;
  writeSimulationParameters(f, db.density, db.gravity, db.depth, db.omega, db.heading);
  const double one = 1.0, six = 6.0;

  f.writeString("/body1/properties/name", "body1");
  f.writeDoubles("/body1/properties/body_number", {1}, &one);
  f.writeDoubles("/body1/properties/cg", {3}, db.reference_point.data(), "Center of gravity", "m");
  f.writeDoubles("/body1/properties/cb", {3}, db.center_of_buoyancy.data(), "Center of buoyancy", "m");
  f.writeDoubles("/body1/properties/disp_vol", {1}, &db.volume, "Displaced volume", "m^3");
  f.writeDoubles("/body1/properties/dof", {1}, &six, "Degrees of freedom");
  f.writeDoubles("/body1/properties/dof_start", {1}, &one, "Degrees of freedom");
  f.writeDoubles("/body1/properties/dof_end", {1}, &six, "Degrees of freedom");

  f.writeDoubles(kHc + "/linear_restoring_stiffness", {6, 6}, packMat6(db.hydrostatic_stiffness, rho * g).data(),
                 "Hydrostatic stiffness matrix (normalized by rho*g)", "N/m");
  writeExact(f, kHc + "/linear_restoring_stiffness", {6, 6}, packMat6(db.hydrostatic_stiffness, 1.0));
  f.writeDoubles(kHc + "/added_mass/all", {6, 6, nf}, packMatrices(db.added_mass, std::vector<double>(nf, rho)).data(),
                 "Added mass (normalized by rho)", "kg");
  writeExact(f, kHc + "/added_mass/all", {6, 6, nf}, packMatrices(db.added_mass, std::vector<double>(nf, 1.0)));
  // The radiation impulse response function as WEC-Sim's radiationIRF.m stores it: K / rho,
  // [6][6][Nt], with its time vector and the frequencies it came from (docs/theory-radiation.md).
  RetardationKernel K;
  if (nf >= 2) {
    K = computeRetardationKernel(db);
    const std::size_t nt = K.samples.size();
    std::vector<double> k(36 * nt), t(nt);
    for (std::size_t n = 0; n < nt; ++n) {
      t[n] = K.dt * double(n);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) k[(i * 6 + j) * nt + n] = K.samples[n](i, j) / rho;
    }
    const std::string irf = kHc + "/radiation_damping/impulse_response_fun";
    f.writeDoubles(irf + "/K", {6, 6, nt}, k.data(), "Impulse response function (normalized by rho)", "");
    f.writeDoubles(irf + "/t", {nt}, t.data(), "Time vector for the impulse response function", "s");
    f.writeDoubles(irf + "/w", {nf}, db.omega.data(), "Frequencies used to compute the impulse response function",
                   "rad/s");
  }
  if (db.has_added_mass_inf) {
    f.writeDoubles(kHc + "/added_mass/inf_freq", {6, 6}, packMat6(db.added_mass_inf, rho).data(),
                   "Infinite frequency added mass (normalized by rho)", "kg");
    writeExact(f, kHc + "/added_mass/inf_freq", {6, 6}, packMat6(db.added_mass_inf, 1.0));
  } else if (nf >= 2) {
    // WEC-Sim requires inf_freq: write the Ogilvie (1964) estimate from A(w) and K, flagged in
    // /bullet_hydro so that our reader leaves has_added_mass_inf false.
    const Mat6 est = estimateAddedMassInf(db.omega, db.added_mass, K).value;
    f.writeDoubles(kHc + "/added_mass/inf_freq", {6, 6}, packMat6(est, rho).data(),
                   "Infinite frequency added mass (normalized by rho), estimated by bullet-hydro from A(w) "
                   "and the retardation kernel (Ogilvie 1964)",
                   "kg");
    f.writeDoubles("/bullet_hydro/added_mass_inf_estimated", {1}, &one);
  }
  std::vector<double> rw(nf);
  for (std::size_t w = 0; w < nf; ++w) rw[w] = rho * db.omega[w];  // B(0) = 0 is written as 0
  f.writeDoubles(kHc + "/radiation_damping/all", {6, 6, nf}, packMatrices(db.damping, rw).data(),
                 "Radiation damping (normalized by rho*w)", "N-s/m");
  writeExact(f, kHc + "/radiation_damping/all", {6, 6, nf}, packMatrices(db.damping, std::vector<double>(nf, 1.0)));
  if (!db.excitation.empty()) writeComplex(f, kHc + "/excitation", db.excitation, nh, nf, rho * g, "excitation force");
  if (!db.froude_krylov.empty())
    writeComplex(f, kHc + "/excitation/froude-krylov", db.froude_krylov, nh, nf, rho * g, "Froude-Krylov force");
  if (!db.diffraction.empty())
    writeComplex(f, kHc + "/excitation/scattering", db.diffraction, nh, nf, rho * g, "scattering force");
  auto real = [](double v) { return v; };
  if (!db.drift_far_field.empty()) {
    f.writeDoubles(kHc + "/mean_drift/momentum_conservation/val", {6, nh, nf},
                   packTable(db.drift_far_field, nh, nf, rho * g, real).data(),
                   "Value of mean drift force (momentum conservation)");
    writeExact(f, kHc + "/mean_drift/momentum_conservation/val", {6, nh, nf}, packTable(db.drift_far_field, nh, nf, 1.0, real));
  }
  if (!db.drift_near_field.empty()) {
    f.writeDoubles(kHc + "/mean_drift/pressure_integration/val", {6, nh, nf},
                   packTable(db.drift_near_field, nh, nf, rho * g, real).data(),
                   "Value of mean drift force (pressure integration)");
    writeExact(f, kHc + "/mean_drift/pressure_integration/val", {6, nh, nf}, packTable(db.drift_near_field, nh, nf, 1.0, real));
  }
  if (!db.drift_middle_field.empty()) {
    f.writeDoubles(kHc + "/mean_drift/control_surface/val", {6, nh, nf},
                   packTable(db.drift_middle_field, nh, nf, rho * g, real).data(),
                   "Value of mean drift force (control surface)");
    writeExact(f, kHc + "/mean_drift/control_surface/val", {6, nh, nf}, packTable(db.drift_middle_field, nh, nf, 1.0, real));
  }

  // bullet-hydro extension (SI, exp(-i w t)).
  f.writeString("/bullet_hydro/time_convention", "exp(-i omega t)");
  f.writeDoubles("/bullet_hydro/heading_rad", {nh}, db.heading.data(), "Wave headings", "rad");
  f.writeDoubles("/bullet_hydro/reference_point", {3}, db.reference_point.data(), "Reference point", "m");
  if (db.has_added_mass_zero)
    f.writeDoubles("/bullet_hydro/added_mass_zero", {6, 6}, packMat6(db.added_mass_zero, 1.0).data(),
                   "Zero-frequency added mass", "kg");
  if (!db.mass_matrix.isZero(0.0))
    f.writeDoubles("/bullet_hydro/mass_matrix", {6, 6}, packMat6(db.mass_matrix, 1.0).data(), "Mass matrix", "kg");
  if (!db.rao.empty()) {
    f.writeDoubles("/bullet_hydro/rao/re", {6, nh, nf},
                   packTable(db.rao, nh, nf, 1.0, [](const Complex& c) { return c.real(); }).data(), "RAO, real part");
    f.writeDoubles("/bullet_hydro/rao/im", {6, nh, nf},
                   packTable(db.rao, nh, nf, 1.0, [](const Complex& c) { return c.imag(); }).data(), "RAO, imaginary part");
  }
}

namespace {

void checkDims(const h5::File& f, const std::string& ds, const std::vector<hsize_t>& dims,
               const std::vector<hsize_t>& expected) {
  // Accept the expected shape, or the same values with singleton dimensions (MATLAB writes
  // vectors as [N][1] and scalars as [1][1]).
  std::vector<hsize_t> a, b;
  for (auto d : dims)
    if (d != 1) a.push_back(d);
  for (auto d : expected)
    if (d != 1) b.push_back(d);
  if (a != b) {
    std::ostringstream s;
    s << "has shape [";
    for (std::size_t i = 0; i < dims.size(); ++i) s << (i ? "," : "") << dims[i];
    s << "], expected [";
    for (std::size_t i = 0; i < expected.size(); ++i) s << (i ? "," : "") << expected[i];
    s << "]";
    f.fail(ds, s.str());
  }
}

// Reads a normalised dataset (shape `expected`) and multiplies element k by scale(k). The writer
// also stores the SI values before normalisation at /bullet_hydro/exact<path>; when that copy
// agrees with the scaled values to 4 ulp (it does unless the standard dataset was edited by
// another program) it is returned instead, which makes our own round trip bit-exact.
std::vector<double> readScaled(const h5::File& f, const std::string& ds, const std::vector<hsize_t>& expected,
                               const std::function<double(std::size_t)>& scale) {
  std::vector<hsize_t> dims;
  std::vector<double> v = f.readDoubles(ds, &dims);
  checkDims(f, ds, dims, expected);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] *= scale(k);
  const std::string exact = "/bullet_hydro/exact" + ds;
  if (!f.exists(exact)) return v;
  const std::vector<double> u = f.readDoubles(exact);
  if (u.size() != v.size()) return v;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (std::isnan(u[k]) && std::isnan(v[k])) continue;
    if (!(std::abs(u[k] - v[k]) <= 4 * 2.220446049250313e-16 * std::max(std::abs(u[k]), std::abs(v[k])))) return v;
  }
  return u;
}

// [6][cols][Nf] -> per frequency the 6 x cols block of rows (body rows, every body's columns).
std::vector<Eigen::MatrixXd> readMatrices(const h5::File& f, const std::string& ds, std::size_t nf, const BodyBlock& bb,
                                          const std::vector<double>& scale) {
  const auto v = readScaled(f, ds, {bb.rows, bb.cols, nf}, [&](std::size_t k) { return scale[k % nf]; });
  std::vector<Eigen::MatrixXd> out(nf, Eigen::MatrixXd(6, static_cast<Eigen::Index>(bb.cols)));
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < bb.cols; ++j)
      for (std::size_t w = 0; w < nf; ++w) out[w](i, j) = v[(i * bb.cols + j) * nf + w];
  return out;
}

Eigen::MatrixXd readRows(const h5::File& f, const std::string& ds, const BodyBlock& bb, double scale) {
  const auto v = readScaled(f, ds, {bb.rows, bb.cols}, [&](std::size_t) { return scale; });
  Eigen::MatrixXd m(6, static_cast<Eigen::Index>(bb.cols));
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < bb.cols; ++j) m(i, j) = v[i * bb.cols + j];
  return m;
}

std::vector<double> readTable(const h5::File& f, const std::string& ds, std::size_t nh, std::size_t nf,
                              double scale = 1.0) {
  return readScaled(f, ds, {6, nh, nf}, [&](std::size_t) { return scale; });
}

bool allNaN(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isnan(x)) return false;
  return true;
}

// Complex table group/{re,im} (or {mag,phase}), conjugated to exp(-i w t). Absent or all-NaN
// (WEC-Sim fills missing parts with NaN) gives an empty table.
std::vector<std::vector<CVec6>> readComplex(const h5::File& f, const std::string& group, std::size_t nh,
                                            std::size_t nf, double scale, bool conjugate) {
  std::vector<double> re, im;  // scaled
  if (f.exists(group + "/re") && f.exists(group + "/im")) {
    re = readTable(f, group + "/re", nh, nf, scale);
    im = readTable(f, group + "/im", nh, nf, scale);
  } else if (f.exists(group + "/mag") && f.exists(group + "/phase")) {
    const auto mag = readTable(f, group + "/mag", nh, nf, scale);
    const auto ph = readTable(f, group + "/phase", nh, nf);
    re.resize(mag.size());
    im.resize(mag.size());
    for (std::size_t i = 0; i < mag.size(); ++i) {
      re[i] = mag[i] * std::cos(ph[i]);
      im[i] = mag[i] * std::sin(ph[i]);
    }
  } else {
    return {};
  }
  if (allNaN(re) && allNaN(im)) return {};
  const double sign = conjugate ? -1.0 : 1.0;
  std::vector<std::vector<CVec6>> t(nh, std::vector<CVec6>(nf));
  for (int k = 0; k < 6; ++k)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nf; ++w) {
        const std::size_t i = (k * nh + h) * nf + w;
        t[h][w][k] = Complex(re[i], sign * im[i]);
      }
  return t;
}

std::vector<std::vector<Vec6>> readReal(const h5::File& f, const std::string& ds, std::size_t nh, std::size_t nf,
                                        double scale) {
  if (!f.exists(ds)) return {};
  const auto v = readTable(f, ds, nh, nf, scale);
  if (allNaN(v)) return {};
  std::vector<std::vector<Vec6>> t(nh, std::vector<Vec6>(nf));
  for (int k = 0; k < 6; ++k)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nf; ++w) t[h][w][k] = v[(k * nh + h) * nf + w];
  return t;
}

// The reader proper, of an open file (on disk or a file image); readBemio runs it in a child
// process first (isolated_read.h).
MultiBodyDatabase readBemioFile(const h5::File& f) {
  const std::string& path = f.path();
  MultiBodyDatabase db;
  db.source = path;
  const std::string sp = "/simulation_parameters";
  db.density = f.readScalar(sp + "/rho");
  db.gravity = f.readScalar(sp + "/g");
  if (f.isString(sp + "/water_depth")) {
    const std::string d = f.readString(sp + "/water_depth");
    if (d != "infinite" && d != "inf") f.fail(sp + "/water_depth", "string value '" + d + "' is not 'infinite'");
    db.depth = kInfiniteDepth;
  } else if (f.exists(sp + "/water_depth")) {
    db.depth = f.readScalar(sp + "/water_depth");
    if (std::isinf(db.depth) || db.depth == 0.0) db.depth = kInfiniteDepth;  // 0 = infinite in NEMOH-derived files
  }
  const bool scaled = f.exists(sp + "/scaled") && f.readScalar(sp + "/scaled") != 0.0;
  db.omega = f.readDoubles(sp + "/w");
  const auto deg = f.readDoubles(sp + "/wave_dir");
  const std::size_t nf = db.omega.size(), nh = deg.size();
  for (double d : deg) db.heading.push_back(d * kPi / 180.0);
  if (f.exists("/bullet_hydro/heading_rad")) {
    // The exact radians, unless wave_dir was edited since.
    const auto rad = f.readDoubles("/bullet_hydro/heading_rad");
    bool same = rad.size() == nh;
    for (std::size_t h = 0; same && h < nh; ++h) same = std::abs(rad[h] - db.heading[h]) <= 1e-12 * std::max(1.0, std::abs(rad[h]));
    if (same) db.heading = rad;
  }
  if (!f.exists("/body1")) f.fail("/body1", "missing (no body in the file)");
  std::size_t B = 0;
  while (f.exists("/body" + std::to_string(B + 1))) ++B;
  const Eigen::Index n = static_cast<Eigen::Index>(6 * B);
  const double rho = db.density, g = db.gravity;
  const double sA = scaled ? 1.0 : rho, sX = scaled ? 1.0 : rho * g;
  std::vector<double> sB(nf);
  for (std::size_t w = 0; w < nf; ++w) sB[w] = scaled ? 1.0 : rho * db.omega[w];
  db.added_mass.assign(nf, Eigen::MatrixXd::Zero(n, n));
  db.damping.assign(nf, Eigen::MatrixXd::Zero(n, n));
  const BodyBlock six;
  // Copies a per-body [6]-row table into the 6B-long vectors of `out`.
  auto place = [&](std::vector<std::vector<Eigen::VectorXcd>>& out, const std::vector<std::vector<CVec6>>& t, std::size_t b) {
    if (t.empty()) return;
    if (out.empty()) out.assign(nh, std::vector<Eigen::VectorXcd>(nf, Eigen::VectorXcd::Zero(n)));
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nf; ++w) out[h][w].segment<6>(6 * static_cast<Eigen::Index>(b)) = t[h][w];
  };
  auto placeReal = [&](std::vector<std::vector<Eigen::VectorXd>>& out, const std::vector<std::vector<Vec6>>& t, std::size_t b) {
    if (t.empty()) return;
    if (out.empty()) out.assign(nh, std::vector<Eigen::VectorXd>(nf, Eigen::VectorXd::Zero(n)));
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nf; ++w) out[h][w].segment<6>(6 * static_cast<Eigen::Index>(b)) = t[h][w];
  };
  for (std::size_t b = 0; b < B; ++b) {
    const std::string body = "/body" + std::to_string(b + 1), hc = body + "/hydro_coeffs";
    BodyBlock bb;
    {
      std::vector<hsize_t> dims;
      f.readDoubles(hc + "/added_mass/all", &dims);
      if (dims.size() != 3 || dims[0] != 6 || dims[1] != 6 * B || dims[2] != nf) {
        std::ostringstream s;
        s << "has shape [";
        for (std::size_t i = 0; i < dims.size(); ++i) s << (i ? "," : "") << dims[i];
        s << "], expected [6][" << 6 * B << "][" << nf << "] (" << B << " bodies, " << nf << " frequencies)";
        f.fail(hc + "/added_mass/all", s.str());
      }
      bb.cols = dims[1];  // body b's rows, every body's columns
    }
    const auto o = static_cast<Eigen::Index>(6 * b);
    const auto A = readMatrices(f, hc + "/added_mass/all", nf, bb, std::vector<double>(nf, sA));
    const auto D = readMatrices(f, hc + "/radiation_damping/all", nf, bb, sB);
    for (std::size_t w = 0; w < nf; ++w) {
      db.added_mass[w].middleRows(o, 6) = A[w];
      db.damping[w].middleRows(o, 6) = D[w];
    }
    const bool inf_estimated =
        f.exists("/bullet_hydro/added_mass_inf_estimated") && f.readScalar("/bullet_hydro/added_mass_inf_estimated") != 0.0;
    if (f.exists(hc + "/added_mass/inf_freq") && !inf_estimated) {
      if (!db.has_added_mass_inf) db.added_mass_inf = Eigen::MatrixXd::Zero(n, n);
      db.has_added_mass_inf = true;
      db.added_mass_inf.middleRows(o, 6) = readRows(f, hc + "/added_mass/inf_freq", bb, sA);
    }
    MultiBodyDatabase::Body props;
    props.name = "body" + std::to_string(b + 1);
    if (f.exists(hc + "/linear_restoring_stiffness"))
      props.hydrostatic_stiffness = readRows(f, hc + "/linear_restoring_stiffness", six, sX);
    place(db.excitation, readComplex(f, hc + "/excitation", nh, nf, sX, true), b);
    place(db.froude_krylov, readComplex(f, hc + "/excitation/froude-krylov", nh, nf, sX, true), b);
    place(db.diffraction, readComplex(f, hc + "/excitation/scattering", nh, nf, sX, true), b);
    placeReal(db.drift_far_field, readReal(f, hc + "/mean_drift/momentum_conservation/val", nh, nf, sX), b);
    auto near = readReal(f, hc + "/mean_drift/pressure_integration/val", nh, nf, sX);
    auto middle = readReal(f, hc + "/mean_drift/control_surface/val", nh, nf, sX);
    // A file with the control surface alone (as some BEMIO writers produce): also the near field.
    if (near.empty()) near = middle;
    placeReal(db.drift_near_field, near, b);
    placeReal(db.drift_middle_field, middle, b);
    const std::string pr = body + "/properties";
    if (f.exists(pr + "/name") && f.isString(pr + "/name")) props.name = f.readString(pr + "/name");
    if (f.exists(pr + "/cg")) {
      const auto cg = f.readDoubles(pr + "/cg", 3);
      props.reference_point = props.cg = Vec3(cg[0], cg[1], cg[2]);
    }
    if (f.exists(pr + "/cb")) {
      const auto cb = f.readDoubles(pr + "/cb", 3);
      props.center_of_buoyancy = Vec3(cb[0], cb[1], cb[2]);
    }
    if (f.exists(pr + "/disp_vol")) props.volume = f.readScalar(pr + "/disp_vol");
    db.bodies.push_back(props);
  }
  // bullet-hydro's extension (one-body files; /bullet_hydro/bodyK/... for several).
  for (std::size_t b = 0; b < B; ++b) {
    const std::string ext = B == 1 ? "/bullet_hydro" : "/bullet_hydro/body" + std::to_string(b + 1);
    if (!f.exists("/body" + std::to_string(b + 1) + "/properties/cg") && f.exists(ext + "/reference_point")) {
      const auto r = f.readDoubles(ext + "/reference_point", 3);
      db.bodies[b].reference_point = db.bodies[b].cg = Vec3(r[0], r[1], r[2]);
    }
    if (f.exists(ext + "/mass_matrix")) db.bodies[b].mass_matrix = readRows(f, ext + "/mass_matrix", six, 1.0);
  }
  if (B == 1) {
    if (f.exists("/bullet_hydro/added_mass_zero")) {
      db.has_added_mass_zero = true;
      db.added_mass_zero = readRows(f, "/bullet_hydro/added_mass_zero", six, 1.0);
    }
    place(db.rao, readComplex(f, "/bullet_hydro/rao", nh, nf, 1.0, false), 0);
  } else {
    // Several bodies (saveMultiBodyBemio): body K's rows of A(0) and its RAOs, SI, exp(-i w t).
    BodyBlock rows;
    rows.cols = 6 * B;
    bool every_zero = true;
    for (std::size_t b = 0; b < B; ++b) every_zero &= f.exists("/bullet_hydro/body" + std::to_string(b + 1) + "/added_mass_zero");
    if (every_zero) {
      db.has_added_mass_zero = true;
      db.added_mass_zero = Eigen::MatrixXd::Zero(n, n);
    }
    for (std::size_t b = 0; b < B; ++b) {
      const std::string ext = "/bullet_hydro/body" + std::to_string(b + 1);
      if (every_zero)
        db.added_mass_zero.middleRows(static_cast<Eigen::Index>(6 * b), 6) = readRows(f, ext + "/added_mass_zero", rows, 1.0);
      place(db.rao, readComplex(f, ext + "/rao", nh, nf, 1.0, false), b);
    }
  }
  db.validate();
  return db;
}

}  // namespace

MultiBodyDatabase readBemio(const std::string& path) {
  MultiBodyDatabase db;
  tryInChildProcess(path, "BEMIO HDF5", [&] { db = readBemioFile(h5::File(path, h5::File::Mode::kRead)); });
  return db;
}

MultiBodyDatabase readBemioFromMemory(const std::string& bytes, const std::string& name) {
  return readBemioFile(h5::File(name, bytes));
}

HydroDatabase loadDatabaseBemio(const std::string& path) { return selectBody(readBemio(path)); }

}  // namespace bhydro

namespace bhydro {

// Several bodies in the BEMIO layout: /bodyK/hydro_coeffs/added_mass/all [6][6B][Nf] (body K's
// rows, every body's columns, as WEC-Sim's writeBEMIOH5.m), excitation [6][Nh][Nf] per body.
// One body is written by saveDatabaseBemio (with the impulse response function).
void saveMultiBodyBemio(const MultiBodyDatabase& db, const std::string& path) {
  db.validate();
  if (db.bodyCount() == 1) return saveDatabaseBemio(db.body(0), path);
  h5::File f(path, h5::File::Mode::kCreate);
  const std::size_t nf = db.omega.size(), nh = db.heading.size(), B = db.bodyCount(), n = 6 * B;
  const double rho = db.density, g = db.gravity;
  writeSimulationParameters(f, db.density, db.gravity, db.depth, db.omega, db.heading);
  const double six = 6.0;
  f.writeString("/bullet_hydro/time_convention", "exp(-i omega t)");
  f.writeDoubles("/bullet_hydro/heading_rad", {nh}, db.heading.data(), "Wave headings", "rad");
  // The kernels of every block on one time grid, and A(inf) by Ogilvie's relation per block when
  // the database has none (WEC-Sim requires inf_freq; flagged as for one body).
  std::vector<std::vector<RetardationKernel>> kernels;
  Eigen::MatrixXd estimated_inf;
  if (nf >= 2) kernels = computeCoupledRetardationKernels(db.omega, db.damping);
  if (!db.has_added_mass_inf && !kernels.empty()) {
    estimated_inf = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t a = 0; a < B; ++a)
      for (std::size_t b = 0; b < B; ++b) {
        std::vector<Mat6> A;
        for (const auto& m : db.added_mass) A.push_back(m.block<6, 6>(static_cast<Eigen::Index>(6 * a), static_cast<Eigen::Index>(6 * b)));
        estimated_inf.block<6, 6>(static_cast<Eigen::Index>(6 * a), static_cast<Eigen::Index>(6 * b)) =
            estimateAddedMassInf(db.omega, A, kernels[a][b]).value;
      }
    const double one = 1.0;
    f.writeDoubles("/bullet_hydro/added_mass_inf_estimated", {1}, &one);
  }
  for (std::size_t b = 0; b < B; ++b) {
    const auto& body = db.bodies[b];
    const std::string k = "/body" + std::to_string(b + 1), hc = k + "/hydro_coeffs";
    const double number = double(b + 1), start = double(6 * b + 1), end = double(6 * b + 6);
    f.writeString(k + "/properties/name", body.name);
    f.writeDoubles(k + "/properties/body_number", {1}, &number);
    f.writeDoubles(k + "/properties/cg", {3}, body.reference_point.data(), "Center of gravity", "m");
    f.writeDoubles(k + "/properties/cb", {3}, body.center_of_buoyancy.data(), "Center of buoyancy", "m");
    f.writeDoubles(k + "/properties/disp_vol", {1}, &body.volume, "Displaced volume", "m^3");
    f.writeDoubles(k + "/properties/dof", {1}, &six, "Degrees of freedom");
    f.writeDoubles(k + "/properties/dof_start", {1}, &start, "Degrees of freedom");
    f.writeDoubles(k + "/properties/dof_end", {1}, &end, "Degrees of freedom");
    const Eigen::Index o = static_cast<Eigen::Index>(6 * b);
    // Body b's rows of the 6B x 6B matrices m[w], [6][6B][m.size()], each divided by scale[w].
    auto rows = [&](const std::vector<Eigen::MatrixXd>& m, const std::vector<double>& scale) {
      const std::size_t count = m.size();
      std::vector<double> out(6 * n * count);
      for (Eigen::Index i = 0; i < 6; ++i)
        for (std::size_t j = 0; j < n; ++j)
          for (std::size_t w = 0; w < count; ++w)
            out[(i * n + j) * count + w] = scale[w] == 0.0 ? 0.0 : m[w](o + i, static_cast<Eigen::Index>(j)) / scale[w];
      return out;
    };
    std::vector<double> rw(nf);
    for (std::size_t w = 0; w < nf; ++w) rw[w] = rho * db.omega[w];
    const std::vector<double> ones(nf, 1.0);
    f.writeDoubles(hc + "/added_mass/all", {6, n, nf}, rows(db.added_mass, std::vector<double>(nf, rho)).data(),
                   "Added mass (normalized by rho)", "kg");
    writeExact(f, hc + "/added_mass/all", {6, n, nf}, rows(db.added_mass, ones));
    f.writeDoubles(hc + "/radiation_damping/all", {6, n, nf}, rows(db.damping, rw).data(),
                   "Radiation damping (normalized by rho*w)", "N-s/m");
    writeExact(f, hc + "/radiation_damping/all", {6, n, nf}, rows(db.damping, ones));
    // The impulse response functions K_ab of body b's rows, [6][6B][Nt] / rho, as WEC-Sim's
    // radiationIRF.m keeps them for several bodies (its ra_K rows of the body).
    if (!kernels.empty()) {
      const std::size_t nt = kernels[b][0].samples.size();
      std::vector<double> kv(6 * n * nt), t(nt);
      for (std::size_t q = 0; q < nt; ++q) t[q] = kernels[b][0].dt * double(q);
      for (std::size_t c = 0; c < B; ++c)
        for (std::size_t q = 0; q < nt && q < kernels[b][c].samples.size(); ++q)
          for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) kv[(std::size_t(i) * n + 6 * c + std::size_t(j)) * nt + q] = kernels[b][c].samples[q](i, j) / rho;
      const std::string irf = hc + "/radiation_damping/impulse_response_fun";
      f.writeDoubles(irf + "/K", {6, n, nt}, kv.data(), "Impulse response function (normalized by rho)", "");
      f.writeDoubles(irf + "/t", {nt}, t.data(), "Time vector for the impulse response function", "s");
      f.writeDoubles(irf + "/w", {nf}, db.omega.data(), "Frequencies used to compute the impulse response function",
                     "rad/s");
    }
    if (db.has_added_mass_inf || !kernels.empty()) {
      const Eigen::MatrixXd& a_inf = db.has_added_mass_inf ? db.added_mass_inf : estimated_inf;
      f.writeDoubles(hc + "/added_mass/inf_freq", {6, n}, rows({a_inf}, {rho}).data(),
                     db.has_added_mass_inf ? "Infinite frequency added mass (normalized by rho)"
                                           : "Infinite frequency added mass (normalized by rho), estimated by "
                                             "bullet-hydro from A(w) and the retardation kernel (Ogilvie 1964)",
                     "kg");
      writeExact(f, hc + "/added_mass/inf_freq", {6, n}, rows({a_inf}, {1.0}));
    }
    f.writeDoubles(hc + "/linear_restoring_stiffness", {6, 6}, packMat6(body.hydrostatic_stiffness, rho * g).data(),
                   "Hydrostatic stiffness matrix (normalized by rho*g)", "N/m");
    writeExact(f, hc + "/linear_restoring_stiffness", {6, 6}, packMat6(body.hydrostatic_stiffness, 1.0));
    auto part = [&](const std::vector<std::vector<Eigen::VectorXcd>>& t, const std::string& group, const std::string& what) {
      if (t.empty()) return;
      writeComplex(f, group, bodyRows<CVec6>(t, o), nh, nf, rho * g, what);
    };
    part(db.excitation, hc + "/excitation", "excitation force");
    part(db.froude_krylov, hc + "/excitation/froude-krylov", "Froude-Krylov force");
    part(db.diffraction, hc + "/excitation/scattering", "scattering force");
    // Mean drift per body (its own hull's near field; far and middle field where a file had them).
    auto drift = [&](const std::vector<std::vector<Eigen::VectorXd>>& t, const std::string& method, const std::string& what) {
      if (t.empty()) return;
      const auto mine = bodyRows<Vec6>(t, o);
      const std::string ds = hc + "/mean_drift/" + method + "/val";
      auto real = [](double v) { return v; };
      f.writeDoubles(ds, {6, nh, nf}, packTable(mine, nh, nf, rho * g, real).data(), "Value of mean drift force (" + what + ")");
      writeExact(f, ds, {6, nh, nf}, packTable(mine, nh, nf, 1.0, real));
    };
    drift(db.drift_far_field, "momentum_conservation", "momentum conservation");
    drift(db.drift_near_field, "pressure_integration", "pressure integration");
    drift(db.drift_middle_field, "control_surface", "control surface");
    const std::string ext = "/bullet_hydro" + k;
    f.writeDoubles(ext + "/reference_point", {3}, body.reference_point.data(), "Reference point", "m");
    if (!body.mass_matrix.isZero(0.0))
      f.writeDoubles(ext + "/mass_matrix", {6, 6}, packMat6(body.mass_matrix, 1.0).data(), "Mass matrix", "kg");
    if (db.has_added_mass_zero)
      f.writeDoubles(ext + "/added_mass_zero", {6, n}, rows({db.added_mass_zero}, {1.0}).data(), "Zero-frequency added mass", "kg");
    if (!db.rao.empty()) {
      const auto mine = bodyRows<CVec6>(db.rao, o);
      f.writeDoubles(ext + "/rao/re", {6, nh, nf}, packTable(mine, nh, nf, 1.0, [](const Complex& c) { return c.real(); }).data(),
                     "RAO, real part");
      f.writeDoubles(ext + "/rao/im", {6, nh, nf}, packTable(mine, nh, nf, 1.0, [](const Complex& c) { return c.imag(); }).data(),
                     "RAO, imaginary part");
    }
  }
}

}  // namespace bhydro
