// The motion and rotation terms of the disturbance potentials on a moving body
// (moving_body_terms_model.h; docs/theory.md, "Second-order terms of a moving body").
// The operators are linear in the motions, so they are built once per wave component from the
// panel table (O(N) each) and every substep costs O(components), not O(N x components).
#include "bhydro/moving_body_terms_model.h"

#include <algorithm>
#include <cmath>

#include "bhydro/diffraction_model.h"
#include "bhydro/error.h"
#include "panel_table_lookup.h"

namespace bhydro {
namespace {

using CMat6 = Eigen::Matrix<Complex, 6, 6>;

// The row [g; r x g]^T of one panel: X . g = [xi; alpha] . [g; r x g] for X = xi + alpha x r.
Eigen::Matrix<Complex, 1, 6> motionRow(const Vec3& r, const Eigen::Vector3cd& g) {
  Eigen::Matrix<Complex, 1, 6> row;
  row << g[0], g[1], g[2], r[1] * g[2] - r[2] * g[1], r[2] * g[0] - r[0] * g[2], r[0] * g[1] - r[1] * g[0];
  return row;
}

// rho sum_i (n6 A)_i [g_i; r_i x g_i]^T: F_III = Re(M) [xi; alpha] for grad dphi/dt = Re(g e^{-iwt}).
CMat6 motionOperator(const Eigen::MatrixXd& normal6, const std::vector<Vec3>& centroid, const Eigen::MatrixXcd& g,
                     double density) {
  CMat6 m = CMat6::Zero();
  for (std::size_t i = 0; i < centroid.size(); ++i) {
    const Eigen::Index r = Eigen::Index(i);
    m += normal6.row(r).transpose().cast<Complex>() * motionRow(centroid[i], g.row(r).transpose());
  }
  return density * m;
}

Vec6 rotate(const Vec3& alpha, const Vec6& f) {
  Vec6 out;
  out << alpha.cross(Vec3(f.head<3>())), alpha.cross(Vec3(f.tail<3>()));
  return out;
}

}  // namespace

MovingBodyTermsModel::MovingBodyTermsModel(const PanelVelocityTable& table, const WaveField& waves,
                                           const MovingBodyTermsOptions& options)
    : table_(table), options_(options) {
  if (table_.empty() || table_.omega.empty() || table_.heading.empty() ||
      table_.diffraction_potential.size() != table_.omega.size() ||
      table_.radiation_potential.size() != table_.omega.size())
    throw Error("moving-body terms (quadratic_velocity \"complete\"): the panel solver's velocities and potentials are "
                "missing (\"database\": \"auto\" is needed)");
  if (!(options_.radiation_omega > 0))
    throw Error("moving-body terms: the radiation frequency must be positive, got " +
                std::to_string(options_.radiation_omega));
  const std::size_t n = table_.centroid.size();
  normal6_.resize(Eigen::Index(n), 6);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& nn = table_.normal[i];
    normal6_.row(Eigen::Index(i)) << nn.x(), nn.y(), nn.z(), table_.centroid[i].cross(nn).transpose();
    normal6_.row(Eigen::Index(i)) *= table_.area[i];
  }
  const auto& comps = waves.components();
  motion_diffraction_.resize(comps.size());
  force_diffraction_.resize(comps.size());
  heading_index_.assign(comps.size(), 0);
  heading_margin_.assign(comps.size(), -1.0);
  heading_yaw_.assign(comps.size(), 0.0);
  for (std::size_t j = 0; j < comps.size(); ++j) {
    heading_cos_.push_back(std::cos(comps[j].heading));
    heading_sin_.push_back(std::sin(comps[j].heading));
    chooseHeading(j, comps[j], 0.0);
  }
  // Radiation at the sea's peak frequency: grad dphi_R/dt = sum_k Re(v_k) dU_k/dt + w Im(v_k) U_k
  // (for U = Re{U e^{-iwt}}, d/dt Re{v U e^{-iwt}} = Re{-i w v U e^{-iwt}}), and the panel force
  // -int -rho dphi_R/dt n dS = rho [Re(P) dU/dt + w Im(P) U], P_jk = int phi_k n_j dS.
  const double wp = options_.radiation_omega;
  const Eigen::MatrixXcd phi = detail::interpolateInOmega(table_.omega, table_.radiation_potential, wp);
  for (int k = 0; k < 6; ++k) {
    std::vector<Eigen::MatrixXcd> mode;
    for (std::size_t w = 0; w < table_.omega.size(); ++w) mode.push_back(table_.radiation[w][std::size_t(k)]);
    motion_radiation_.push_back(
        motionOperator(normal6_, table_.centroid, detail::interpolateInOmega(table_.omega, mode, wp), options_.density));
    radiation_potential_force_.col(k) = options_.density * (normal6_.transpose().cast<Complex>() * phi.col(k));
  }
}

// The tabulated heading nearest the component's heading relative to the yaw, and how far the
// yaw may move before another one is nearer: each distance |remainder(beta - psi - beta_h)|
// changes by at most |d psi|, so the choice holds while |d psi| < (second nearest - nearest) / 2.
// Rebuilds the component's operators when the choice changes.
void MovingBodyTermsModel::chooseHeading(std::size_t j, const WaveComponent& c, double yaw) {
  const double relative = c.heading - yaw;
  const std::size_t best = detail::nearestHeadingIndex(table_.heading, relative);
  const double nearest = std::abs(std::remainder(relative - table_.heading[best], 2 * kPi));
  double second = kPi;
  for (std::size_t h = 0; h < table_.heading.size(); ++h)
    if (h != best) second = std::min(second, std::abs(std::remainder(relative - table_.heading[h], 2 * kPi)));
  const bool rebuild = heading_margin_[j] < 0 || best != heading_index_[j];
  heading_index_[j] = best;
  heading_margin_[j] = 0.5 * (second - nearest);
  heading_yaw_[j] = yaw;
  if (rebuild) buildComponent(j, c);
}

// Per unit amplitude at the component's frequency and nearest tabulated heading:
// grad dphi_D/dt = -i w v_D, and F_D = -int p n dS with p = -rho dphi_D/dt = i w rho phi_D, so
// F_D = -i w rho int phi_D n dS (n out of the body, the table's).
void MovingBodyTermsModel::buildComponent(std::size_t j, const WaveComponent& c) {
  const std::size_t h = heading_index_[j];
  const Complex minus_iw(0.0, -c.omega);
  motion_diffraction_[j] = motionOperator(
      normal6_, table_.centroid, minus_iw * detail::diffractionVelocityAt(table_, h, c.omega), options_.density);
  std::vector<Eigen::VectorXcd> at_heading;
  for (std::size_t w = 0; w < table_.omega.size(); ++w) at_heading.push_back(table_.diffraction_potential[w][h]);
  const Eigen::VectorXcd phi = detail::interpolateInOmega(table_.omega, at_heading, c.omega);
  force_diffraction_[j] = minus_iw * options_.density * (normal6_.transpose().cast<Complex>() * phi);
}

MovingBodyTerms MovingBodyTermsModel::terms(const ForceContext& c) {
  const WaveField& waves = *c.waves;
  const auto& comps = waves.components();
  if (comps.size() != motion_diffraction_.size())
    throw Error("moving-body terms: the wave field changed after the model was built");
  const Mat3 R = c.state.pose.orientation.normalized().toRotationMatrix();
  const double yaw = rollPitchYawFromQuaternion(c.state.pose.orientation).z();
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  // Roll and pitch: the small rotation of the body from its yawed axes, the axial vector of
  // Rz^T R (R ~ I + [alpha x] to first order); its yaw part is zero by construction.
  const Mat3 Rt = Rz.transpose() * R;
  const Vec3 alpha_tilt(0.5 * (Rt(2, 1) - Rt(1, 2)), 0.5 * (Rt(0, 2) - Rt(2, 0)), 0.0);
  // First-order motions about the moving averages (yawed axes).
  const double yaw_unwrapped = have_yaw_ ? last_yaw_ + std::remainder(yaw - last_yaw_, 2 * kPi) : yaw;
  Vec3 xi = Vec3::Zero();
  double yaw_oscillation = 0.0;
  if (!history_.empty()) {
    const double count = double(history_.size());
    xi = Rz.transpose() * (c.state.pose.position - position_sum_ / count);
    yaw_oscillation = yaw_unwrapped - yaw_sum_ / count;
  }
  Vec6 X;
  X << xi, alpha_tilt.x(), alpha_tilt.y(), yaw_oscillation;
  const Vec3 xo = wavePhasePoint(c.state.pose, options_.phase_origin);
  const double ramp = waves.ramp(c.time);
  // Re(sum_c M_c e_c) X = sum_c Re(e_c (M_c X)): 36 complex-by-real products per component.
  const Eigen::Matrix<Complex, 6, 1> Xc = X.cast<Complex>();
  CVec6 motion_d = CVec6::Zero(), force_d = CVec6::Zero(), shift = CVec6::Zero();
  const double cos_yaw = std::cos(yaw), sin_yaw = std::sin(yaw);
  for (std::size_t j = 0; j < comps.size(); ++j) {
    const WaveComponent& w = comps[j];
    if (std::abs(std::remainder(yaw - heading_yaw_[j], 2 * kPi)) >= heading_margin_[j]) chooseHeading(j, w, yaw);
    // Incident-wave phase at the panel solution's phase origin, as the diffraction model.
    const double theta = w.wavenumber * (xo.x() * heading_cos_[j] + xo.y() * heading_sin_[j]) + w.phase -
                         w.omega * c.time;
    const Complex e = std::polar(ramp * w.amplitude, theta);
    motion_d += e * (motion_diffraction_[j] * Xc);
    const CVec6 f = force_diffraction_[j] * e;
    force_d += f;
    // The diffraction model takes the phase at the current position x_O = mean + xi_h: to first
    // order in xi its force is F_D (1 + i k . xi_h), whose second part is taken back here.
    // k . xi_h in yawed axes: cos(beta - psi) xi_x + sin(beta - psi) xi_y.
    const double cos_rel = heading_cos_[j] * cos_yaw + heading_sin_[j] * sin_yaw;
    const double sin_rel = heading_sin_[j] * cos_yaw - heading_cos_[j] * sin_yaw;
    shift += Complex(0.0, w.wavenumber * (cos_rel * xi.x() + sin_rel * xi.y())) * f;
  }
  const Vec6 U = detail::bodyAxesVelocity(c.state);
  const Vec6& dU = acceleration_.value();
  const double wp = options_.radiation_omega;
  MovingBodyTerms out;
  out.motion = motion_d.real();
  for (int k = 0; k < 6; ++k) {
    const CMat6& m = motion_radiation_[std::size_t(k)];
    out.motion += (m.real() * dU[k] + wp * m.imag() * U[k]) * X;
  }
  if (options_.diffraction_follows_body) out.phase_shift = -shift.real();
  // First-order disturbance force on the hull at rest, less the added-mass part HydroWorld
  // already applies in the rotated body axes: F_D + F_R - (-A(inf) dU/dt).
  // Only the forces the body has are rotated.
  Vec6 first_order = options_.added_mass_inf * dU;
  if (options_.has_radiation)
    first_order += radiation_potential_force_.real() * dU + wp * radiation_potential_force_.imag() * U;
  if (options_.diffraction_follows_body) first_order += force_d.real();
  out.rotation = rotate(alpha_tilt, first_order);
  Vec6 omega_cross_v = Vec6::Zero();
  omega_cross_v.head<3>() = Vec3(U.tail<3>()).cross(Vec3(U.head<3>()));
  out.added_mass_frame = options_.added_mass_inf * omega_cross_v;
  return out;
}

Wrench MovingBodyTermsModel::compute(const ForceContext& c) {
  MovingBodyTerms t = terms(c);
  const double yaw = rollPitchYawFromQuaternion(c.state.pose.orientation).z();
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  for (Vec6* v : {&t.motion, &t.phase_shift, &t.rotation, &t.added_mass_frame}) {
    v->head<3>() = Rz * Vec3(v->head<3>());
    v->tail<3>() = Rz * Vec3(v->tail<3>());
  }
  last_ = t;
  const Vec6 total = t.total();
  Wrench out;
  out.force = total.head<3>();
  out.moment = total.tail<3>();
  return out;
}

void MovingBodyTermsModel::endStep(const ForceContext& c) {
  // dU/dt at the end of the substep, the state the next compute() starts from.
  acceleration_.add(c.time, c.state);
  // Moving averages over one period of the radiation frequency (a boxcar, which removes a
  // harmonic at that frequency and its multiples).
  const double yaw = rollPitchYawFromQuaternion(c.state.pose.orientation).z();
  last_yaw_ = have_yaw_ ? last_yaw_ + std::remainder(yaw - last_yaw_, 2 * kPi) : yaw;
  have_yaw_ = true;
  history_.push_back({c.time, c.state.pose.position, last_yaw_});
  position_sum_ += c.state.pose.position;
  yaw_sum_ += last_yaw_;
  const double period = 2 * kPi / options_.radiation_omega;
  while (history_.size() > 1 && history_.front().time <= c.time - period + 1e-9 * period) {
    position_sum_ -= history_.front().position;
    yaw_sum_ -= history_.front().yaw;
    history_.pop_front();
  }
}

std::vector<std::string> MovingBodyTermsModel::channelNames() const {
  std::vector<std::string> out;
  for (const char* term : {"motion", "phase_shift", "rotation", "added_mass_frame"})
    for (const char* axis : {"fx", "fy", "fz", "mx", "my", "mz"}) out.push_back(std::string(term) + "_" + axis);
  return out;
}

void MovingBodyTermsModel::channelValues(std::vector<double>& out) const {
  for (const Vec6* v : {&last_.motion, &last_.phase_shift, &last_.rotation, &last_.added_mass_frame})
    for (int i = 0; i < 6; ++i) out.push_back((*v)[i]);
}

}  // namespace bhydro
