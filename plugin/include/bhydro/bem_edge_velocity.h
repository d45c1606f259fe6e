// The fluid velocity on the panels next to a sharp convex edge of the hull (a cylinder's bilge,
// a barge's keel corners) and the quadrature of the second-order pressure over them
// (docs/theory-bem.md, sec. 8.2, "Sharp edges").
//
// At a convex edge whose faces meet at a fluid angle alpha (3 pi / 2 for a right angle) the
// potential behaves as phi ~ c0 + c1 r^lambda cos(lambda theta), lambda = pi / alpha (2/3 at a
// right angle; Newman 1977, "Marine Hydrodynamics", sec. 4.9, flow around a corner; Lamb 1932,
// art. 63), r the distance from the edge: the velocity across the edge grows as r^(lambda - 1)
// and the quadratic pressure -rho/2 |grad phi|^2 as r^(2 lambda - 2), integrable but not by the
// centroid rule, which misses a fixed fraction of the first panel row's integral at every mesh
// size, while the polynomial gradient fit of PanelGradient is biased on that row.
//
// On every panel that touches such an edge (a vertex or a side on it) the tangential velocity is
// fitted with a basis that contains the singular term,
//   phi_j - phi_i - V_i (x_j - x_i) . n_i = g_t a_j + c1 (r_j^lambda - r_i^lambda) + c2 (r_j - r_i),
// a_j the coordinate along the edge, over the same stencil (the panels on the same face that share
// a vertex with panel i), so that the velocity anywhere on the panel is
//   v(r) = V_i n_i + g_t t + (lambda c1 r^(lambda - 1) + c2) m
// (t along the edge, m across it in the panel's plane, away from it). The panel's integrals are
// taken with points along m on the midlines of the level sets r = const, at the nodes of a
// 3-point Gauss rule in u = r^(1/3) (r = u^3 makes r^(-2/3) dr = 3 du smooth) on each piece of
// the triangle between its vertex values of r, exact for r^(-2/3), r^(-1/3) and 1 times the
// triangle's piecewise-linear width (so for |a r^(-1/3) + b|^2 at a right-angled edge).
#pragma once

#include <array>
#include <vector>

#include "bhydro/bem_solver.h"

namespace bhydro::bem {

// One quadrature point of an edge panel.
struct EdgePoint {
  std::size_t panel = 0;        // the panel it lies on
  Vec3 position = Vec3::Zero();  // m, on the panel, world axes of the panel mesh
  Vec3 normal = Vec3::Zero();    // the panel's unit normal, out of the body
  double weight = 0.0;          // m^2, its share of the panel's area (the panel's points sum to its area)
};

class EdgeVelocity {
 public:
  // triangles: the panels' vertices welded by position (indices into a common vertex list);
  // panels_at_vertex: the panels of each welded vertex; max_normal_angle: the stencil's and the
  // edge's threshold, rad (faces whose normals differ by more meet at a sharp edge).
  EdgeVelocity(const PanelMesh& panels, const std::vector<std::array<std::size_t, 3>>& triangles,
               const std::vector<std::vector<std::size_t>>& panels_at_vertex, double max_normal_angle);
  EdgeVelocity() = default;

  const std::vector<EdgePoint>& points() const { return points_; }
  // Whether panel i touches a sharp convex edge (its second-order integrals are the points').
  bool isEdgePanel(std::size_t i) const { return i < edge_panel_.size() && edge_panel_[i]; }
  std::size_t edgePanelCount() const;

  // E x 3 velocity at the points for each column of phi (N x m) and vn (N x m).
  std::vector<Eigen::MatrixXcd> velocity(const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn) const;

 private:
  struct Term {
    std::size_t panel;
    Vec3 c;     // coefficient of phi_j - phi_i - V_i dn, a tangent vector of the point's panel
    double dn;  // (x_j - x_i) . n_i
  };
  std::vector<EdgePoint> points_;
  std::vector<std::vector<Term>> stencil_;  // per point
  std::vector<char> edge_panel_;
};

}  // namespace bhydro::bem
