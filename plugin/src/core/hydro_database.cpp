#include "bhydro/hydro_database.h"

#include <cmath>
#include <sstream>
#include <type_traits>

#include "bhydro/error.h"

namespace bhydro {
namespace {

template <typename M>
bool allFinite(const M& m) {
  return m.array().isFinite().all();
}

bool allFiniteComplex(const CVec6& v) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i].real()) || !std::isfinite(v[i].imag())) return false;
  }
  return true;
}

void fail(const HydroDatabase& db, const std::string& what) {
  throw Error("hydrodynamic database '" + db.source + "': " + what);
}

void checkPerHeading(const HydroDatabase& db, const std::vector<std::vector<CVec6>>& table,
                     const char* name, bool required) {
  if (table.empty() && !required) return;
  if (table.size() != db.heading.size()) {
    std::ostringstream s;
    s << "field '" << name << "' has " << table.size() << " headings, expected " << db.heading.size();
    fail(db, s.str());
  }
  for (std::size_t h = 0; h < table.size(); ++h) {
    if (table[h].size() != db.omega.size()) {
      std::ostringstream s;
      s << "field '" << name << "' heading " << h << " has " << table[h].size()
        << " frequencies, expected " << db.omega.size();
      fail(db, s.str());
    }
    for (std::size_t w = 0; w < table[h].size(); ++w) {
      if (!allFiniteComplex(table[h][w])) {
        std::ostringstream s;
        s << "field '" << name << "' has a non-finite value at heading " << h << ", frequency " << w;
        fail(db, s.str());
      }
    }
  }
}

void checkPerHeadingReal(const HydroDatabase& db, const std::vector<std::vector<Vec6>>& table, const char* name) {
  if (table.empty()) return;
  if (table.size() != db.heading.size()) {
    std::ostringstream s;
    s << "field '" << name << "' has " << table.size() << " headings, expected " << db.heading.size();
    fail(db, s.str());
  }
  for (std::size_t h = 0; h < table.size(); ++h) {
    if (table[h].size() != db.omega.size()) {
      std::ostringstream s;
      s << "field '" << name << "' heading " << h << " has " << table[h].size() << " frequencies, expected "
        << db.omega.size();
      fail(db, s.str());
    }
    for (std::size_t w = 0; w < table[h].size(); ++w)
      if (!allFinite(table[h][w])) {
        std::ostringstream s;
        s << "field '" << name << "' has a non-finite value at heading " << h << ", frequency " << w;
        fail(db, s.str());
      }
  }
}

}  // namespace

void HydroDatabase::validate() const {
  if (!(density > 0) || !(gravity > 0) || !(depth > 0)) fail(*this, "density, gravity and depth must be positive");
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega[i]) || omega[i] < 0) fail(*this, "field 'omega' has a negative or non-finite value");
    if (i > 0 && !(omega[i] > omega[i - 1])) fail(*this, "field 'omega' is not strictly increasing");
  }
  for (std::size_t i = 1; i < heading.size(); ++i) {
    if (!(heading[i] > heading[i - 1])) fail(*this, "field 'heading' is not strictly increasing");
  }
  if (added_mass.size() != omega.size()) fail(*this, "field 'added_mass' does not have one matrix per frequency");
  if (damping.size() != omega.size()) fail(*this, "field 'damping' does not have one matrix per frequency");
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!allFinite(added_mass[i]) || !allFinite(damping[i])) {
      std::ostringstream s;
      s << "non-finite added mass or damping at frequency " << i << " (omega = " << omega[i] << ")";
      fail(*this, s.str());
    }
  }
  checkPerHeading(*this, excitation, "excitation", false);
  checkPerHeading(*this, froude_krylov, "froude_krylov", false);
  checkPerHeading(*this, diffraction, "diffraction", false);
  checkPerHeading(*this, rao, "rao", false);
  checkPerHeadingReal(*this, drift_near_field, "drift_near_field");
  checkPerHeadingReal(*this, drift_far_field, "drift_far_field");
  checkPerHeadingReal(*this, drift_middle_field, "drift_middle_field");
  if (!allFinite(added_mass_inf) || !allFinite(added_mass_zero) || !allFinite(hydrostatic_stiffness) ||
      !allFinite(mass_matrix) || !allFinite(reference_point) || !allFinite(center_of_buoyancy) ||
      !std::isfinite(volume))
    fail(*this, "non-finite value in added_mass_inf, added_mass_zero, hydrostatics, mass_matrix or reference_point");
}

void moveReferencePoint(HydroDatabase& db, const Vec3& new_point) {
  const Vec3 r = db.reference_point - new_point;
  if (r.norm() == 0.0) return;
  Mat3 rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Mat6 T = Mat6::Identity();
  T.topRightCorner<3, 3>() = -rx;
  auto matrix = [&](Mat6& a) { a = T.transpose() * a * T; };
  for (auto& a : db.added_mass) matrix(a);
  for (auto& b : db.damping) matrix(b);
  matrix(db.added_mass_inf);
  matrix(db.added_mass_zero);
  if (!db.mass_matrix.isZero()) matrix(db.mass_matrix);
  auto vectors = [&](std::vector<std::vector<CVec6>>& table) {
    for (auto& row : table)
      for (auto& f : row) {
        const Eigen::Matrix<Complex, 3, 1> F = f.head<3>();
        f.tail<3>() += rx.cast<Complex>() * F;
      }
  };
  vectors(db.excitation);
  vectors(db.froude_krylov);
  vectors(db.diffraction);
  for (auto& row : db.drift_near_field)
    for (auto& f : row) f.tail<3>() += rx * Vec3(f.head<3>());
  for (auto& row : db.drift_far_field)
    for (auto& f : row) f.tail<3>() += rx * Vec3(f.head<3>());
  for (auto& row : db.drift_middle_field)
    for (auto& f : row) f.tail<3>() += rx * Vec3(f.head<3>());
  // RAOs are motions of the reference point.
  for (auto& row : db.rao)
    for (auto& x : row) {
      const Eigen::Matrix<Complex, 3, 1> th = x.tail<3>();
      // x_new = x_old + theta x (new - old) = x_old - theta x r = x_old + r x theta
      x.head<3>() += rx.cast<Complex>() * th;
    }
  db.reference_point = new_point;
}

}  // namespace bhydro

// ---- MultiBodyDatabase ----
namespace bhydro {
namespace {

void failMulti(const MultiBodyDatabase& db, const std::string& what) {
  throw Error("hydrodynamic database '" + db.source + "': " + what);
}

template <typename Vec>
void checkMultiTable(const MultiBodyDatabase& db, const std::vector<std::vector<Vec>>& table, const char* name) {
  if (table.empty()) return;
  const auto n = static_cast<Eigen::Index>(db.dofCount());
  if (table.size() != db.heading.size())
    failMulti(db, std::string("field '") + name + "' has " + std::to_string(table.size()) + " headings, expected " +
                      std::to_string(db.heading.size()));
  for (std::size_t h = 0; h < table.size(); ++h) {
    if (table[h].size() != db.omega.size())
      failMulti(db, std::string("field '") + name + "' heading " + std::to_string(h) + " has " +
                        std::to_string(table[h].size()) + " frequencies, expected " + std::to_string(db.omega.size()));
    for (std::size_t w = 0; w < table[h].size(); ++w) {
      if (table[h][w].size() != n)
        failMulti(db, std::string("field '") + name + "' has " + std::to_string(table[h][w].size()) +
                          " values at heading " + std::to_string(h) + ", frequency " + std::to_string(w) +
                          ", expected 6 x " + std::to_string(db.bodyCount()) + " bodies");
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(std::abs(table[h][w][i])))
          failMulti(db, std::string("field '") + name + "' has a non-finite value at heading " + std::to_string(h) +
                            ", frequency " + std::to_string(w) + " (omega = " + std::to_string(db.omega[w]) + ")");
    }
  }
}

template <typename Vec, typename Out>
std::vector<std::vector<Out>> bodyTable(const std::vector<std::vector<Vec>>& table, std::size_t b) {
  std::vector<std::vector<Out>> out(table.size());
  for (std::size_t h = 0; h < table.size(); ++h)
    for (const auto& v : table[h]) out[h].push_back(v.template segment<6>(6 * static_cast<Eigen::Index>(b)));
  return out;
}

template <typename Out, typename In>
std::vector<std::vector<Out>> wholeTable(const std::vector<std::vector<In>>& table) {
  std::vector<std::vector<Out>> out(table.size());
  for (std::size_t h = 0; h < table.size(); ++h)
    for (const auto& v : table[h]) out[h].push_back(v);
  return out;
}

}  // namespace

void MultiBodyDatabase::validate() const {
  if (bodies.empty()) failMulti(*this, "has no body");
  if (!(density > 0) || !(gravity > 0) || !(depth > 0)) failMulti(*this, "density, gravity and depth must be positive");
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega[i]) || omega[i] < 0) failMulti(*this, "field 'omega' has a negative or non-finite value");
    if (i > 0 && !(omega[i] > omega[i - 1])) failMulti(*this, "field 'omega' is not strictly increasing");
  }
  for (std::size_t i = 1; i < heading.size(); ++i)
    if (!(heading[i] > heading[i - 1])) failMulti(*this, "field 'heading' is not strictly increasing");
  const auto n = static_cast<Eigen::Index>(dofCount());
  auto square = [&](const Eigen::MatrixXd& m, const std::string& what) {
    if (m.rows() != n || m.cols() != n)
      failMulti(*this, what + " is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + ", expected " +
                           std::to_string(n) + " x " + std::to_string(n) + " (" + std::to_string(bodyCount()) +
                           " bodies)");
    if (!m.array().isFinite().all()) failMulti(*this, what + " has a non-finite value");
  };
  if (added_mass.size() != omega.size()) failMulti(*this, "field 'added_mass' does not have one matrix per frequency");
  if (damping.size() != omega.size()) failMulti(*this, "field 'damping' does not have one matrix per frequency");
  for (std::size_t w = 0; w < omega.size(); ++w) {
    const std::string at = " at frequency " + std::to_string(w) + " (omega = " + std::to_string(omega[w]) + ")";
    square(added_mass[w], "field 'added_mass'" + at);
    square(damping[w], "field 'damping'" + at);
  }
  if (has_added_mass_inf) square(added_mass_inf, "field 'added_mass_inf'");
  if (has_added_mass_zero) square(added_mass_zero, "field 'added_mass_zero'");
  checkMultiTable(*this, excitation, "excitation");
  checkMultiTable(*this, froude_krylov, "froude_krylov");
  checkMultiTable(*this, diffraction, "diffraction");
  checkMultiTable(*this, rao, "rao");
  checkMultiTable(*this, drift_near_field, "drift_near_field");
  checkMultiTable(*this, drift_far_field, "drift_far_field");
  checkMultiTable(*this, drift_middle_field, "drift_middle_field");
  for (const auto& b : bodies)
    if (!b.reference_point.allFinite() || !b.cg.allFinite() || !std::isfinite(b.volume) ||
        !b.hydrostatic_stiffness.allFinite() || !b.mass_matrix.allFinite())
      failMulti(*this, "body '" + b.name + "' has a non-finite reference point, CG, volume, stiffness or mass");
}

HydroDatabase MultiBodyDatabase::body(std::size_t b) const {
  if (b >= bodies.size())
    throw Error("hydrodynamic database '" + source + "': body " + std::to_string(b + 1) + " requested, the file has " +
                std::to_string(bodies.size()));
  const Body& body = bodies[b];
  HydroDatabase db;
  db.source = bodies.size() == 1 ? source : source + " (body " + std::to_string(b + 1) + " '" + body.name + "')";
  db.density = density;
  db.gravity = gravity;
  db.depth = depth;
  db.reference_point = body.reference_point;
  db.omega = omega;
  db.heading = heading;
  const auto o = static_cast<Eigen::Index>(6 * b);
  for (const auto& a : added_mass) db.added_mass.push_back(a.block<6, 6>(o, o));
  for (const auto& d : damping) db.damping.push_back(d.block<6, 6>(o, o));
  db.has_added_mass_inf = has_added_mass_inf;
  if (has_added_mass_inf) db.added_mass_inf = added_mass_inf.block<6, 6>(o, o);
  db.has_added_mass_zero = has_added_mass_zero;
  if (has_added_mass_zero) db.added_mass_zero = added_mass_zero.block<6, 6>(o, o);
  db.excitation = bodyTable<Eigen::VectorXcd, CVec6>(excitation, b);
  db.froude_krylov = bodyTable<Eigen::VectorXcd, CVec6>(froude_krylov, b);
  db.diffraction = bodyTable<Eigen::VectorXcd, CVec6>(diffraction, b);
  db.rao = bodyTable<Eigen::VectorXcd, CVec6>(rao, b);
  db.drift_near_field = bodyTable<Eigen::VectorXd, Vec6>(drift_near_field, b);
  db.drift_far_field = bodyTable<Eigen::VectorXd, Vec6>(drift_far_field, b);
  db.drift_middle_field = bodyTable<Eigen::VectorXd, Vec6>(drift_middle_field, b);
  db.hydrostatic_stiffness = body.hydrostatic_stiffness;
  db.volume = body.volume;
  db.center_of_buoyancy = body.center_of_buoyancy;
  db.mass_matrix = body.mass_matrix;
  return db;
}

MultiBodyDatabase MultiBodyDatabase::fromSingle(const HydroDatabase& db, const std::string& name) {
  MultiBodyDatabase m;
  m.source = db.source;
  m.density = db.density;
  m.gravity = db.gravity;
  m.depth = db.depth;
  Body b;
  b.name = name;
  b.reference_point = db.reference_point;
  b.cg = db.reference_point;
  b.volume = db.volume;
  b.center_of_buoyancy = db.center_of_buoyancy;
  b.hydrostatic_stiffness = db.hydrostatic_stiffness;
  b.mass_matrix = db.mass_matrix;
  m.bodies.push_back(b);
  m.omega = db.omega;
  m.heading = db.heading;
  for (const auto& a : db.added_mass) m.added_mass.emplace_back(a);
  for (const auto& d : db.damping) m.damping.emplace_back(d);
  m.has_added_mass_inf = db.has_added_mass_inf;
  if (db.has_added_mass_inf) m.added_mass_inf = db.added_mass_inf;
  m.has_added_mass_zero = db.has_added_mass_zero;
  if (db.has_added_mass_zero) m.added_mass_zero = db.added_mass_zero;
  m.excitation = wholeTable<Eigen::VectorXcd>(db.excitation);
  m.froude_krylov = wholeTable<Eigen::VectorXcd>(db.froude_krylov);
  m.diffraction = wholeTable<Eigen::VectorXcd>(db.diffraction);
  m.rao = wholeTable<Eigen::VectorXcd>(db.rao);
  m.drift_near_field = wholeTable<Eigen::VectorXd>(db.drift_near_field);
  m.drift_far_field = wholeTable<Eigen::VectorXd>(db.drift_far_field);
  m.drift_middle_field = wholeTable<Eigen::VectorXd>(db.drift_middle_field);
  return m;
}

HydroDatabase selectBody(const MultiBodyDatabase& db, int body_one_based) {
  if (body_one_based == 0) {
    if (db.bodyCount() != 1) {
      std::string names;
      for (std::size_t b = 0; b < db.bodyCount(); ++b)
        names += (b ? ", " : "") + std::to_string(b + 1) + " '" + db.bodies[b].name + "'";
      throw Error("hydrodynamic database '" + db.source + "' holds " + std::to_string(db.bodyCount()) +
                  " bodies (" + names + "): say which with the database's 'body' (1-based)");
    }
    return db.body(0);
  }
  if (body_one_based < 1 || static_cast<std::size_t>(body_one_based) > db.bodyCount())
    throw Error("hydrodynamic database '" + db.source + "': body " + std::to_string(body_one_based) +
                " requested, the file has " + std::to_string(db.bodyCount()) + " (1-based)");
  return db.body(static_cast<std::size_t>(body_one_based - 1));
}

}  // namespace bhydro

namespace bhydro {
namespace {

// The rigid-body transform of a 6-vector of velocities from a point to one `r = old - new`
// away, T = [I, -[r]x; 0, I] (one-body moveReferencePoint above).
Mat3 crossMatrix(const Vec3& r) {
  Mat3 rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return rx;
}

}  // namespace

MultiBodyDatabase selectBodies(const MultiBodyDatabase& db, const std::vector<std::size_t>& bodies) {
  std::vector<bool> seen(db.bodyCount(), false);
  for (std::size_t b : bodies) {
    if (b >= db.bodyCount())
      failMulti(db, "body " + std::to_string(b + 1) + " requested, the file has " + std::to_string(db.bodyCount()));
    if (seen[b]) failMulti(db, "body " + std::to_string(b + 1) + " ('" + db.bodies[b].name + "') requested twice");
    seen[b] = true;
  }
  const auto n = static_cast<Eigen::Index>(6 * bodies.size());
  auto sub = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(n, n);
    for (std::size_t i = 0; i < bodies.size(); ++i)
      for (std::size_t j = 0; j < bodies.size(); ++j)
        out.block<6, 6>(Eigen::Index(6 * i), Eigen::Index(6 * j)) =
            m.block<6, 6>(Eigen::Index(6 * bodies[i]), Eigen::Index(6 * bodies[j]));
    return out;
  };
  auto subTable = [&](const auto& table) {
    std::decay_t<decltype(table)> out(table.size());
    for (std::size_t h = 0; h < table.size(); ++h)
      for (const auto& v : table[h]) {
        typename std::decay_t<decltype(v)> s(n);
        for (std::size_t i = 0; i < bodies.size(); ++i)
          s.template segment<6>(Eigen::Index(6 * i)) = v.template segment<6>(Eigen::Index(6 * bodies[i]));
        out[h].push_back(s);
      }
    return out;
  };
  MultiBodyDatabase out;
  out.source = db.source;
  out.density = db.density;
  out.gravity = db.gravity;
  out.depth = db.depth;
  for (std::size_t b : bodies) out.bodies.push_back(db.bodies[b]);
  out.omega = db.omega;
  out.heading = db.heading;
  for (const auto& a : db.added_mass) out.added_mass.push_back(sub(a));
  for (const auto& d : db.damping) out.damping.push_back(sub(d));
  out.has_added_mass_inf = db.has_added_mass_inf;
  if (db.has_added_mass_inf) out.added_mass_inf = sub(db.added_mass_inf);
  out.has_added_mass_zero = db.has_added_mass_zero;
  if (db.has_added_mass_zero) out.added_mass_zero = sub(db.added_mass_zero);
  out.excitation = subTable(db.excitation);
  out.froude_krylov = subTable(db.froude_krylov);
  out.diffraction = subTable(db.diffraction);
  out.rao = subTable(db.rao);
  out.drift_near_field = subTable(db.drift_near_field);
  out.drift_far_field = subTable(db.drift_far_field);
  out.warnings = db.warnings;
  return out;
}

void moveReferencePoints(MultiBodyDatabase& db, const std::vector<Vec3>& new_points) {
  if (new_points.size() != db.bodyCount())
    failMulti(db, std::to_string(new_points.size()) + " reference points given for " + std::to_string(db.bodyCount()) +
                      " bodies");
  const auto n = static_cast<Eigen::Index>(db.dofCount());
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  std::vector<Mat3> rx(db.bodyCount());
  for (std::size_t b = 0; b < db.bodyCount(); ++b) {
    rx[b] = crossMatrix(db.bodies[b].reference_point - new_points[b]);
    T.block<3, 3>(Eigen::Index(6 * b), Eigen::Index(6 * b + 3)) = -rx[b];
  }
  auto matrix = [&](Eigen::MatrixXd& a) { a = T.transpose() * a * T; };
  for (auto& a : db.added_mass) matrix(a);
  for (auto& d : db.damping) matrix(d);
  if (db.has_added_mass_inf) matrix(db.added_mass_inf);
  if (db.has_added_mass_zero) matrix(db.added_mass_zero);
  auto forces = [&](auto& table) {
    for (auto& row : table)
      for (auto& f : row)
        for (std::size_t b = 0; b < db.bodyCount(); ++b) {
          const auto at = Eigen::Index(6 * b);
          const auto F = f.template segment<3>(at).eval();
          f.template segment<3>(at + 3) += rx[b].cast<typename std::decay_t<decltype(f)>::Scalar>() * F;
        }
  };
  forces(db.excitation);
  forces(db.froude_krylov);
  forces(db.diffraction);
  forces(db.drift_near_field);
  forces(db.drift_far_field);
  for (auto& row : db.rao)
    for (auto& x : row)
      for (std::size_t b = 0; b < db.bodyCount(); ++b) {
        const auto at = Eigen::Index(6 * b);
        const Eigen::Matrix<Complex, 3, 1> theta = x.segment<3>(at + 3);
        x.segment<3>(at) += rx[b].cast<Complex>() * theta;
      }
  for (std::size_t b = 0; b < db.bodyCount(); ++b) {
    MultiBodyDatabase::Body& body = db.bodies[b];
    if (!body.mass_matrix.isZero()) {
      const Mat6 Tb = T.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b));
      body.mass_matrix = Tb.transpose() * body.mass_matrix * Tb;
    }
    body.reference_point = new_points[b];
  }
}

}  // namespace bhydro
