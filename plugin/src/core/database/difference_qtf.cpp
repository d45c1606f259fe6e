// The difference-frequency QTF table (bhydro/difference_qtf.h).
#include "bhydro/difference_qtf.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro {

namespace {

void checkIncreasing(const std::vector<double>& v, const std::string& source, const char* field) {
  if (v.empty()) throw Error("QTF '" + source + "': " + field + " is empty");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw Error("QTF '" + source + "': " + field + "[" + std::to_string(i) + "] is not finite");
    if (i > 0 && !(v[i] > v[i - 1]))
      throw Error("QTF '" + source + "': " + field + " is not strictly increasing at index " + std::to_string(i) +
                  " (" + std::to_string(v[i - 1]) + ", " + std::to_string(v[i]) + ")");
  }
}

}  // namespace

DifferenceQtf emptyDifferenceQtf(const std::vector<double>& omega, const std::vector<double>& heading) {
  DifferenceQtf q;
  q.omega = omega;
  q.heading = heading;
  q.values.assign(heading.size(), std::vector<std::vector<CVec6>>(omega.size(), std::vector<CVec6>(omega.size(), CVec6::Zero())));
  return q;
}

void DifferenceQtf::validate(double hermitian_tolerance) const {
  checkIncreasing(omega, source, "omega");
  checkIncreasing(heading, source, "heading");
  if (omega.front() <= 0) throw Error("QTF '" + source + "': omega[0] = " + std::to_string(omega.front()) + " must be > 0");
  const std::size_t n = omega.size();
  if (values.size() != heading.size())
    throw Error("QTF '" + source + "': values has " + std::to_string(values.size()) + " headings, heading has " +
                std::to_string(heading.size()));
  double largest = 0.0;
  for (std::size_t h = 0; h < values.size(); ++h) {
    if (values[h].size() != n)
      throw Error("QTF '" + source + "': values[" + std::to_string(h) + "] has " + std::to_string(values[h].size()) +
                  " rows, omega has " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      if (values[h][i].size() != n)
        throw Error("QTF '" + source + "': values[" + std::to_string(h) + "][" + std::to_string(i) + "] has " +
                    std::to_string(values[h][i].size()) + " columns, omega has " + std::to_string(n));
      for (std::size_t j = 0; j < n; ++j) {
        if (!values[h][i][j].allFinite())
          throw Error("QTF '" + source + "': values[" + std::to_string(h) + "][" + std::to_string(i) + "][" +
                      std::to_string(j) + "] is not finite");
        largest = std::max(largest, values[h][i][j].cwiseAbs().maxCoeff());
      }
    }
  }
  // T(w_j, w_i) = conj(T(w_i, w_j)): the force of a pair is real (difference_qtf.h).
  for (std::size_t h = 0; h < values.size(); ++h)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j) {
        const double gap = (values[h][j][i] - values[h][i][j].conjugate()).cwiseAbs().maxCoeff();
        if (gap > hermitian_tolerance * largest) {
          std::ostringstream s;
          s << "QTF '" << source << "': T(w_j, w_i) is not conj(T(w_i, w_j)) at heading "
            << heading[h] * 180.0 / kPi << " deg, w_i = " << omega[i] << ", w_j = " << omega[j] << " rad/s (off by "
            << gap << ", largest |T| " << largest << ")";
          throw Error(s.str());
        }
      }
}

void DifferenceQtf::moveReferencePoint(const Vec3& new_point) {
  const Vec3 r = reference_point - new_point;
  Mat3 rx;  // r x . as a matrix
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  for (auto& per_heading : values)
    for (auto& row : per_heading)
      for (CVec6& t : row) {
        const Eigen::Vector3cd f = t.head<3>();
        t.tail<3>() += rx.cast<Complex>() * f;
      }
  reference_point = new_point;
}

}  // namespace bhydro
