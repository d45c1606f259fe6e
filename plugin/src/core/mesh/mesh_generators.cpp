#include "bhydro/mesh_generators.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro {
namespace {

// Builds a triangle soup; validateMesh then welds the shared vertices.
struct SoupBuilder {
  TriangleMesh mesh;
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(a);
    mesh.vertices.push_back(b);
    mesh.vertices.push_back(c);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  // Quad a-b-c-d, counter-clockwise seen from outside, as two triangles. The diagonal is chosen
  // by properties that a reflection about the planes x = 0 or y = 0 leaves unchanged, so that
  // mirror-image quads are split into mirror-image triangles and a hull generated symmetric is
  // symmetric panel by panel (the panel solver then solves a half or a quarter of the problem,
  // bem::detectSymmetry): first the larger of the smaller triangle areas (which also avoids a
  // sliver, e.g. a triangle in the centre plane where three corners lie on it), then, for equal
  // areas, the diagonal through the corner nearest the planes (smallest |x|, then |y|, then z).
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    auto area = [](const Vec3& p, const Vec3& q, const Vec3& r) { return 0.5 * (q - p).cross(r - p).norm(); };
    const double ac = std::min(area(a, b, c), area(a, c, d)), bd = std::min(area(a, b, d), area(b, c, d));
    bool split_ac;
    if (std::abs(ac - bd) > 1e-9 * std::max(ac, bd)) {
      split_ac = ac > bd;
    } else {
      const double tol = 1e-9 * (1.0 + std::max({a.norm(), b.norm(), c.norm(), d.norm()}));
      // p before q in the order (|x|, |y|, z), values within tol equal.
      auto before = [tol](const Vec3& p, const Vec3& q) {
        const double k[3][2] = {{std::abs(p.x()), std::abs(q.x())}, {std::abs(p.y()), std::abs(q.y())}, {p.z(), q.z()}};
        for (const auto& kk : k)
          if (std::abs(kk[0] - kk[1]) > tol) return kk[0] < kk[1];
        return false;
      };
      const Vec3& first_ac = before(c, a) ? c : a;
      const Vec3& first_bd = before(d, b) ? d : b;
      split_ac = !before(first_bd, first_ac);
    }
    if (split_ac) {
      triangle(a, b, c);
      triangle(a, c, d);
    } else {
      triangle(a, b, d);
      triangle(b, c, d);
    }
  }
  // Planar grid origin + s u + t v, s, t in [0, 1], normal along u x v; node spacing graded
  // towards the four edges by `grading` (gradedBothEnds below; 0: uniform).
  void grid(const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv, double grading = 0.0);
  TriangleMesh finish(const std::string& name) {
    mesh.name = name;
    MeshValidationOptions options;
    options.require_closed = true;
    options.fix_orientation = false;  // generators are outward by construction; a test checks it
    validateMesh(mesh, options);
    return std::move(mesh);
  }
};

// Panel nodes graded towards sharp edges: the node at s in [0, 1] of a row of panels (s = i / n)
// moves to a blend of uniform and cosine (Chebyshev-Lobatto) spacing,
//   both ends:  (1 - g) s + g (1 - cos(pi s)) / 2,    towards s = 1:  (1 - g) s + g sin(pi s / 2),
// g = 0 uniform, g = 1 the full cosine spacing, whose end panels are about pi^2 / (4 n^2) (both
// ends) or pi^2 / (8 n^2) (one end) of the length instead of 1 / n: they resolve the singular
// velocity at a right-angled edge (phi ~ r^(2/3); docs/theory-bem.md, sec. 8.2).
double gradedBothEnds(double s, double g) { return (1.0 - g) * s + g * 0.5 * (1.0 - std::cos(kPi * s)); }
double gradedTowardsEnd(double s, double g) { return (1.0 - g) * s + g * std::sin(0.5 * kPi * s); }

void SoupBuilder::grid(const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv, double grading) {
  auto at = [&](int i, int j) {
    return origin + u * gradedBothEnds(double(i) / nu, grading) + v * gradedBothEnds(double(j) / nv, grading);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("mesh generator: " + what);
}

// Disc of radius R at height z split into `rings` rings and `n` sectors; normal +z or -z; ring
// radii graded towards the rim by `grading` (gradedTowardsEnd; 0: uniform).
void disc(SoupBuilder& b, double R, double z, int n, int rings, bool up, double grading = 0.0) {
  auto point = [&](int ring, int i) {
    const double r = R * gradedTowardsEnd(double(ring) / rings, grading);
    const double phi = 2.0 * kPi * i / n;
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  for (int i = 0; i < n; ++i) {
    const Vec3 centre(0, 0, z);
    if (up) b.triangle(centre, point(1, i), point(1, i + 1));
    else b.triangle(centre, point(1, i + 1), point(1, i));
    for (int m = 1; m < rings; ++m) {
      if (up) b.quad(point(m, i), point(m + 1, i), point(m + 1, i + 1), point(m, i + 1));
      else b.quad(point(m, i), point(m, i + 1), point(m + 1, i + 1), point(m + 1, i));
    }
  }
}

}  // namespace

TriangleMesh makeVerticalCylinder(const CylinderSpec& s) {
  require(s.radius > 0 && s.draft > 0 && s.freeboard > 0, "cylinder radius, draft and freeboard must be positive");
  require(s.circumferential >= 3 && s.side_submerged >= 1 && s.side_above >= 1 && s.bottom_rings >= 1 &&
              s.deck_rings >= 1,
          "cylinder panel counts must be at least 3 around and 1 otherwise");
  require(s.grading >= 0.0 && s.grading <= 1.0, "cylinder grading must be in [0, 1], got " + std::to_string(s.grading));
  SoupBuilder b;
  const int n = s.circumferential;
  auto side = [&](int i, double z) {
    const double phi = 2.0 * kPi * i / n;
    return Vec3(s.radius * std::cos(phi), s.radius * std::sin(phi), z);
  };
  // Side rows with a row boundary exactly on the calm waterline.
  std::vector<double> zs;
  // The wetted side graded towards the bilge and the waterline, the keel's rings towards the bilge.
  for (int j = 0; j <= s.side_submerged; ++j)
    zs.push_back(-s.draft + s.draft * gradedBothEnds(double(j) / s.side_submerged, s.grading));
  for (int j = 1; j <= s.side_above; ++j) zs.push_back(s.freeboard * j / s.side_above);
  for (int i = 0; i < n; ++i)
    for (std::size_t j = 0; j + 1 < zs.size(); ++j)
      b.quad(side(i, zs[j]), side(i + 1, zs[j]), side(i + 1, zs[j + 1]), side(i, zs[j + 1]));
  disc(b, s.radius, -s.draft, n, s.bottom_rings, false, s.grading);
  disc(b, s.radius, s.freeboard, n, s.deck_rings, true);
  std::ostringstream name;
  name << "cylinder R=" << s.radius << " T=" << s.draft << " F=" << s.freeboard;
  return b.finish(name.str());
}

TriangleMesh makeAnnularCylinder(const AnnulusSpec& s) {
  require(s.inner_radius > 0 && s.outer_radius > s.inner_radius && s.draft > 0 && s.freeboard > 0,
          "annulus needs 0 < inner_radius < outer_radius and positive draft and freeboard");
  require(s.circumferential >= 3 && s.side_submerged >= 1 && s.side_above >= 1 && s.radial >= 1,
          "annulus panel counts must be at least 3 around and 1 otherwise");
  SoupBuilder b;
  const int n = s.circumferential;
  auto at = [&](double r, int i, double z) {
    const double phi = 2.0 * kPi * i / n;
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  std::vector<double> zs;
  for (int j = 0; j <= s.side_submerged; ++j) zs.push_back(-s.draft + s.draft * j / s.side_submerged);
  for (int j = 1; j <= s.side_above; ++j) zs.push_back(s.freeboard * j / s.side_above);
  const double ro = s.outer_radius, ri = s.inner_radius;
  for (int i = 0; i < n; ++i) {
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      // Outer wall facing out, inner wall facing the axis (counter-clockwise seen from the water).
      b.quad(at(ro, i, zs[j]), at(ro, i + 1, zs[j]), at(ro, i + 1, zs[j + 1]), at(ro, i, zs[j + 1]));
      b.quad(at(ri, i + 1, zs[j]), at(ri, i, zs[j]), at(ri, i, zs[j + 1]), at(ri, i + 1, zs[j + 1]));
    }
    for (int k = 0; k < s.radial; ++k) {
      const double r0 = ri + (ro - ri) * k / s.radial, r1 = ri + (ro - ri) * (k + 1) / s.radial;
      b.quad(at(r0, i, s.freeboard), at(r1, i, s.freeboard), at(r1, i + 1, s.freeboard), at(r0, i + 1, s.freeboard));
      b.quad(at(r0, i + 1, -s.draft), at(r1, i + 1, -s.draft), at(r1, i, -s.draft), at(r0, i, -s.draft));
    }
  }
  std::ostringstream name;
  name << "annulus Ri=" << ri << " Ro=" << ro << " T=" << s.draft << " F=" << s.freeboard;
  return b.finish(name.str());
}

TriangleMesh makeBottomMountedCylinder(double radius, double depth, int around, int rows, double freeboard) {
  CylinderSpec s;
  s.radius = radius;
  s.draft = depth;
  s.freeboard = freeboard;
  s.circumferential = around;
  s.side_submerged = rows;
  s.side_above = 1;
  s.bottom_rings = 2;  // on the bed: not wetted
  s.deck_rings = 1;
  return makeVerticalCylinder(s);
}

TriangleMesh makeSeedCylinder1(double freeboard) {
  // 32 x 5 = 160 side panels and 32 x 5 = 160 bottom panels below water (seed paper, Fig. 1).
  CylinderSpec s;
  s.radius = 1.0;
  s.draft = 1.0;
  s.freeboard = freeboard;
  s.circumferential = 32;
  s.side_submerged = 5;
  s.bottom_rings = 5;
  s.side_above = 2;
  s.deck_rings = 3;
  return makeVerticalCylinder(s);
}

TriangleMesh makeSeedCylinder2(double freeboard) {
  // 24 x 10 = 240 side panels and 24 x 5 = 120 bottom panels below water (seed paper).
  CylinderSpec s;
  s.radius = 4.0;
  s.draft = 7.9;
  s.freeboard = freeboard;
  s.circumferential = 24;
  s.side_submerged = 10;
  s.bottom_rings = 5;
  s.side_above = 2;
  s.deck_rings = 3;
  return makeVerticalCylinder(s);
}

TriangleMesh makeSphere(double radius, int n_lat, int n_lon, const Vec3& center) {
  require(radius > 0, "sphere radius must be positive");
  require(n_lat >= 2 && n_lon >= 3, "sphere needs n_lat >= 2 and n_lon >= 3");
  SoupBuilder b;
  auto point = [&](int i, int j) {
    const double th = kPi * i / n_lat;
    const double ph = 2.0 * kPi * j / n_lon;
    return Vec3(center.x() + radius * std::sin(th) * std::cos(ph), center.y() + radius * std::sin(th) * std::sin(ph),
                center.z() + radius * std::cos(th));
  };
  for (int i = 0; i < n_lat; ++i)
    for (int j = 0; j < n_lon; ++j) {
      // Polar quads collapse to triangles; validateMesh drops the zero-area halves.
      b.quad(point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1));
    }
  std::ostringstream name;
  name << "sphere R=" << radius;
  return b.finish(name.str());
}

TriangleMesh makeBox(double L, double B, double T, double F, int nx, int ny, int nz, double grading) {
  require(L > 0 && B > 0 && T > 0 && F > 0, "box length, beam, draft and freeboard must be positive");
  require(nx >= 1 && ny >= 1 && nz >= 1, "box panel counts must be >= 1");
  require(grading >= 0.0 && grading <= 1.0, "box grading must be in [0, 1], got " + std::to_string(grading));
  const double g = grading;
  SoupBuilder b;
  const Vec3 ex(L, 0, 0), ey(0, B, 0), ezb(0, 0, T), eza(0, 0, F);
  const int nza = std::max(1, nz / 2);
  const Vec3 o(-L / 2, -B / 2, -T);
  b.grid(o, ey, ex, ny, nx, g);                     // keel, -z
  b.grid(o + ezb + eza, ex, ey, nx, ny, g);         // deck, +z
  for (int part = 0; part < 2; ++part) {            // below and above the waterline
    const Vec3 base = part == 0 ? o : o + ezb;
    const Vec3 ez = part == 0 ? ezb : eza;
    const int m = part == 0 ? nz : nza;
    b.grid(base, ex, ez, nx, m, g);                 // y = -B/2, -y
    b.grid(base + ey, ez, ex, m, nx, g);            // y = +B/2, +y
    b.grid(base, ez, ey, m, ny, g);                 // x = -L/2, -x
    b.grid(base + ex, ey, ez, ny, m, g);            // x = +L/2, +x
  }
  std::ostringstream name;
  name << "box L=" << L << " B=" << B << " T=" << T;
  return b.finish(name.str());
}

TriangleMesh makeWigleyHull(double L, double B, double T, double F, int nx, int nz) {
  require(L > 0 && B > 0 && T > 0 && F > 0, "Wigley hull length, beam, draft and freeboard must be positive");
  require(nx >= 2 && nz >= 1, "Wigley hull needs nx >= 2 and nz >= 1");
  SoupBuilder b;
  std::vector<double> zs;
  for (int j = 0; j <= nz; ++j) zs.push_back(-T + T * j / nz);
  const int nza = 2;
  for (int j = 1; j <= nza; ++j) zs.push_back(F * j / nza);
  auto halfBreadth = [&](double x, double z) {
    const double ax = 1.0 - (2.0 * x / L) * (2.0 * x / L);
    const double zz = std::min(z, 0.0);
    const double az = 1.0 - (zz / T) * (zz / T);
    return 0.5 * B * std::max(ax, 0.0) * std::max(az, 0.0);
  };
  auto xs = [&](int i) { return -0.5 * L + L * i / nx; };
  auto p = [&](int i, std::size_t j, double side) {
    const double x = xs(i);
    return Vec3(x, side * halfBreadth(x, zs[j]), zs[j]);
  };
  for (int i = 0; i < nx; ++i)
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      // At the keel corners fore and aft three corners of the quad lie in the centre plane y = 0;
      // quad() picks the diagonal that keeps a triangle out of it (no zero-thickness fin).
      b.quad(p(i, j, 1), p(i, j + 1, 1), p(i + 1, j + 1, 1), p(i + 1, j, 1));      // starboard, +y
      b.quad(p(i, j, -1), p(i + 1, j, -1), p(i + 1, j + 1, -1), p(i, j + 1, -1));  // port, -y
    }
  const std::size_t top = zs.size() - 1;
  for (int i = 0; i < nx; ++i) b.quad(p(i, top, -1), p(i + 1, top, -1), p(i + 1, top, 1), p(i, top, 1));
  std::ostringstream name;
  name << "Wigley hull L=" << L << " B=" << B << " T=" << T;
  return b.finish(name.str());
}

namespace {

void requireFerry(const FerrySpec& s) {
  require(s.length > 0 && s.beam > 0 && s.draft > 0 && s.car_deck_height > 0,
          "ferry length, beam, draft and car_deck_height must be positive");
  require(s.depth > s.draft, "ferry depth (keel to car deck) must exceed the draft");
  require(s.entrance_length > 0 && s.run_length > 0 && s.entrance_length + s.run_length < s.length,
          "ferry entrance_length and run_length must be positive and leave a parallel middle body");
  require(s.transom_fraction > 0 && s.transom_fraction <= 1, "ferry transom_fraction must lie in (0, 1]");
  require(s.nx >= 3 && s.ny >= 1 && s.nz >= 1, "ferry panel counts need nx >= 3, ny >= 1, nz >= 1");
}

// Stations along x: the ends of the run, middle body and entrance, each part split into panel
// columns in proportion to its length (at least one each).
std::vector<double> ferryStations(const FerrySpec& s) {
  const double x0 = -0.5 * s.length, xr = x0 + s.run_length, xe = 0.5 * s.length - s.entrance_length;
  const double ends[4] = {x0, xr, xe, 0.5 * s.length};
  std::vector<double> xs{x0};
  for (int part = 0; part < 3; ++part) {
    const double a = ends[part], b = ends[part + 1];
    const int n = std::max(1, static_cast<int>(std::lround(s.nx * (b - a) / s.length)));
    for (int i = 1; i <= n; ++i) xs.push_back(a + (b - a) * i / n);
  }
  return xs;
}

}  // namespace

double ferryHalfBreadth(const FerrySpec& s, double x) {
  const double half = 0.5 * s.beam, xr = -0.5 * s.length + s.run_length, xe = 0.5 * s.length - s.entrance_length;
  if (x < -0.5 * s.length || x > 0.5 * s.length) return 0.0;
  if (x > xe) {
    const double u = (x - xe) / s.entrance_length;
    return half * (1.0 - u * u);
  }
  if (x < xr) {
    const double u = (xr - x) / s.run_length;
    return half * (1.0 - (1.0 - s.transom_fraction) * u * u);
  }
  return half;
}

double ferryWaterplaneArea(const FerrySpec& s) {
  // 2 int b dx over the three parts: int_0^1 (1 - u^2) du = 2/3, int_0^1 (1 - (1 - t) u^2) du = 1 - (1 - t)/3.
  const double middle = s.length - s.entrance_length - s.run_length;
  return s.beam * (middle + s.entrance_length * 2.0 / 3.0 + s.run_length * (1.0 - (1.0 - s.transom_fraction) / 3.0));
}

TriangleMesh makeFerryHull(const FerrySpec& s) {
  requireFerry(s);
  const std::vector<double> xs = ferryStations(s);
  // Rows: nz below the waterline, nz/2 from it to the car deck, nz/2 from there to the upper deck,
  // so that row boundaries lie on the waterline and on the car deck.
  const double z_keel = -s.draft, z_car = s.depth - s.draft, z_top = z_car + s.car_deck_height;
  const int n_up = std::max(1, s.nz / 2);
  std::vector<double> zs;
  for (int j = 0; j <= s.nz; ++j) zs.push_back(z_keel + s.draft * j / s.nz);
  for (int j = 1; j <= n_up; ++j) zs.push_back(z_car * j / n_up);
  for (int j = 1; j <= n_up; ++j) zs.push_back(z_car + s.car_deck_height * j / n_up);
  // Across: y_k = b (2k/ny - 1). At the stem b = 0 and a station's points coincide: the quads
  // touching it fall to triangles and their degenerate halves are dropped by validateMesh.
  auto across = [&](std::size_t i, int k, double z) {
    const double b = ferryHalfBreadth(s, xs[i]);
    return Vec3(xs[i], b * (2.0 * k / s.ny - 1.0), z);
  };
  auto side = [&](std::size_t i, std::size_t j, double sign) {
    return Vec3(xs[i], sign * ferryHalfBreadth(s, xs[i]), zs[j]);
  };
  SoupBuilder b;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
      b.quad(side(i, j, 1), side(i, j + 1, 1), side(i + 1, j + 1, 1), side(i + 1, j, 1));      // port, +y
      b.quad(side(i, j, -1), side(i + 1, j, -1), side(i + 1, j + 1, -1), side(i, j + 1, -1));  // starboard, -y
    }
    for (int k = 0; k < s.ny; ++k) {
      b.quad(across(i, k, z_keel), across(i, k + 1, z_keel), across(i + 1, k + 1, z_keel), across(i + 1, k, z_keel));
      b.quad(across(i, k, z_top), across(i + 1, k, z_top), across(i + 1, k + 1, z_top), across(i, k + 1, z_top));
    }
  }
  for (std::size_t j = 0; j + 1 < zs.size(); ++j)  // transom, -x
    for (int k = 0; k < s.ny; ++k)
      b.quad(across(0, k, zs[j]), across(0, k, zs[j + 1]), across(0, k + 1, zs[j + 1]), across(0, k + 1, zs[j]));
  std::ostringstream name;
  name << "ferry L=" << s.length << " B=" << s.beam << " T=" << s.draft << " D=" << s.depth;
  return b.finish(name.str());
}

}  // namespace bhydro
