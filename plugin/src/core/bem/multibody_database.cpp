// A joint panel solution as a multi-body database and back (bhydro/bem_multibody.h).
#include <cmath>

#include "bhydro/bem_multibody.h"
#include "bhydro/error.h"
#include "bhydro/radiation_kernel.h"
#include "bhydro/waves.h"

namespace bhydro::bem {
namespace {

// exp(i k (x_o cos b + y_o sin b)) for each heading and frequency: moves the phase reference of
// a force per unit wave amplitude from `origin` to the world's origin, since the incident wave
// reaches `origin` with phase -k (x_o cos b + y_o sin b) (docs/conventions.md).
std::vector<std::vector<Complex>> phaseToWorld(const std::vector<double>& omega, const std::vector<double>& heading,
                                               double depth, double gravity, const Vec3& origin) {
  std::vector<std::vector<Complex>> shift(heading.size(), std::vector<Complex>(omega.size(), 1.0));
  if (origin.x() == 0.0 && origin.y() == 0.0) return shift;
  for (std::size_t w = 0; w < omega.size(); ++w) {
    const double k = std::isfinite(depth) ? solveDispersion(omega[w], depth, gravity) : omega[w] * omega[w] / gravity;
    for (std::size_t h = 0; h < heading.size(); ++h)
      shift[h][w] = std::polar(1.0, k * (origin.x() * std::cos(heading[h]) + origin.y() * std::sin(heading[h])));
  }
  return shift;
}

template <typename Table>
Table shifted(const Table& table, const std::vector<std::vector<Complex>>& shift) {
  Table out = table;
  for (std::size_t h = 0; h < out.size(); ++h)
    for (std::size_t w = 0; w < out[h].size(); ++w) out[h][w] *= shift[h][w];
  return out;
}

}  // namespace

MultiBodyDatabase toDatabase(const MultiBodyBemResult& r, const std::string& source) {
  MultiBodyDatabase db;
  db.source = source;
  db.density = r.density;
  db.gravity = r.gravity;
  db.depth = r.depth;
  for (std::size_t b = 0; b < r.bodyCount(); ++b) {
    MultiBodyDatabase::Body body;
    body.name = r.names[b];
    body.reference_point = r.reference_points[b];
    body.cg = r.reference_points[b];
    body.volume = b < r.volume.size() ? r.volume[b] : 0.0;
    if (r.hydrostatic_stiffness.size()) body.hydrostatic_stiffness = r.block(r.hydrostatic_stiffness, b, b);
    if (r.mass.size()) body.mass_matrix = r.block(r.mass, b, b);
    db.bodies.push_back(body);
  }
  db.omega = r.omega;
  db.heading = r.heading;
  db.added_mass = r.added_mass;
  db.damping = r.damping;
  db.has_added_mass_inf = r.has_added_mass_inf;
  db.added_mass_inf = r.added_mass_inf;
  db.has_added_mass_zero = r.has_added_mass_zero;
  db.added_mass_zero = r.added_mass_zero;
  db.excitation = r.excitation;
  db.froude_krylov = r.froude_krylov;
  db.diffraction = r.diffraction;
  db.rao = r.rao;
  return db;
}

MultiBodyBemResult fromDatabase(const MultiBodyDatabase& db, const Vec3& file_origin) {
  db.validate();
  MultiBodyBemResult r;
  const std::size_t nb = db.bodyCount();
  const auto n = static_cast<Eigen::Index>(db.dofCount());
  r.density = db.density;
  r.gravity = db.gravity;
  r.depth = db.depth;
  for (const auto& b : db.bodies) {
    r.names.push_back(b.name);
    r.reference_points.push_back(b.reference_point + file_origin);
    r.volume.push_back(b.volume);
  }
  r.omega = db.omega;
  r.heading = db.heading;
  r.added_mass = db.added_mass;
  r.damping = db.damping;
  r.has_added_mass_zero = db.has_added_mass_zero;
  r.added_mass_zero = db.added_mass_zero;
  r.has_added_mass_inf = db.has_added_mass_inf;
  r.added_mass_inf = db.added_mass_inf;
  if (!r.has_added_mass_inf && db.omega.size() >= 3) {
    // Ogilvie's relation per block, from the block's own kernel (docs/theory-radiation.md, sec. 3).
    r.added_mass_inf = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t a = 0; a < nb; ++a)
      for (std::size_t b = 0; b < nb; ++b) {
        std::vector<Mat6> A, B;
        for (std::size_t w = 0; w < db.omega.size(); ++w) {
          A.push_back(r.block(db.added_mass[w], a, b));
          B.push_back(r.block(db.damping[w], a, b));
        }
        const RetardationKernel kernel = computeRetardationKernel(db.omega, B);
        r.added_mass_inf.block<6, 6>(Eigen::Index(6 * a), Eigen::Index(6 * b)) =
            estimateAddedMassInf(db.omega, A, kernel).value;
      }
    r.has_added_mass_inf = true;
  }
  const auto shift = phaseToWorld(db.omega, db.heading, db.depth, db.gravity, file_origin);
  r.excitation = shifted(db.excitation, shift);
  r.froude_krylov = shifted(db.froude_krylov, shift);
  r.diffraction = shifted(db.diffraction, shift);
  r.rao = shifted(db.rao, shift);
  r.hydrostatic_stiffness = Eigen::MatrixXd::Zero(n, n);
  r.mass = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t b = 0; b < nb; ++b) {
    r.hydrostatic_stiffness.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = db.bodies[b].hydrostatic_stiffness;
    r.mass.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = db.bodies[b].mass_matrix;
  }
  return r;
}

}  // namespace bhydro::bem
