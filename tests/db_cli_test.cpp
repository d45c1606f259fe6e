// bhydro db info / convert / plot (apps/bhydro/cmd_db.cpp), the mesh transform options of
// bhydro hydrostatics and mesh check, and a round trip: panel solver -> each writer (JSON, BEMIO,
// and a Capytaine NetCDF written the way Capytaine writes it) -> each reader -> the same values.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bhydro/bem_solver.h"
#include "bhydro/database_io.h"
#include "bhydro/mesh.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/scene.h"
#include "test_support.h"

using namespace bhydro;

namespace {

// A small heaving cylinder solved at three frequencies and two headings (coarse: seconds).
MultiBodyDatabase solvedCylinder() {
  CylinderSpec c;
  c.radius = 1.0;
  c.draft = 1.0;
  c.circumferential = 16;
  c.side_submerged = 3;
  c.bottom_rings = 3;
  bem::BemOptions o;
  o.omega = {0.6, 1.2, 2.0};
  o.heading = {0.0, kPi / 4};
  o.reference_point = Vec3(0, 0, -0.3);
  o.compute_limits = true;
  o.drift = false;
  MultiBodyDatabase db = MultiBodyDatabase::fromSingle(bem::solveHydroDatabase(makeVerticalCylinder(c), o), "cyl");
  return db;
}

void expectSame(const MultiBodyDatabase& a, const MultiBodyDatabase& b, double rel, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.omega.size(), b.omega.size());
  ASSERT_EQ(a.heading.size(), b.heading.size());
  EXPECT_EQ(a.bodyCount(), b.bodyCount());
  const double sa = a.added_mass.back().norm(), sb = a.damping.back().norm();
  for (std::size_t w = 0; w < a.omega.size(); ++w) {
    EXPECT_NEAR(a.omega[w], b.omega[w], rel * a.omega[w]);
    EXPECT_LE((a.added_mass[w] - b.added_mass[w]).norm(), rel * sa);
    EXPECT_LE((a.damping[w] - b.damping[w]).norm(), rel * sb);
    for (std::size_t h = 0; h < a.heading.size(); ++h)
      EXPECT_LE((a.excitation[h][w] - b.excitation[h][w]).norm(), rel * a.excitation[h][w].norm());
  }
  EXPECT_LE((a.bodies[0].reference_point - b.bodies[0].reference_point).norm(), 1e-12);
  EXPECT_EQ(a.density, b.density);
}

// The solver's database written as Capytaine writes a dataset (NetCDF4, one body, dofs by name).
void writeAsCapytaine(const MultiBodyDatabase& db, const std::string& path) {
  int id, d_w, d_h, d_r, d_i, d_c;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  const std::size_t nw = db.omega.size(), nh = db.heading.size();
  nc_def_dim(id, "omega", nw, &d_w);
  nc_def_dim(id, "wave_direction", nh, &d_h);
  nc_def_dim(id, "radiating_dof", 6, &d_r);
  nc_def_dim(id, "influenced_dof", 6, &d_i);
  nc_def_dim(id, "complex", 2, &d_c);
  int v_w, v_h, v_r, v_i, v_c, v_a, v_b, v_fk, v_d, v_rho, v_g, v_depth, v_rc;
  nc_def_var(id, "omega", NC_DOUBLE, 1, &d_w, &v_w);
  nc_def_var(id, "wave_direction", NC_DOUBLE, 1, &d_h, &v_h);
  nc_def_var(id, "radiating_dof", NC_STRING, 1, &d_r, &v_r);
  nc_def_var(id, "influenced_dof", NC_STRING, 1, &d_i, &v_i);
  nc_def_var(id, "complex", NC_STRING, 1, &d_c, &v_c);
  nc_def_var(id, "rho", NC_DOUBLE, 0, nullptr, &v_rho);
  nc_def_var(id, "g", NC_DOUBLE, 0, nullptr, &v_g);
  nc_def_var(id, "water_depth", NC_DOUBLE, 0, nullptr, &v_depth);
  int d_p;
  nc_def_dim(id, "point", 3, &d_p);
  nc_def_var(id, "rotation_center", NC_DOUBLE, 1, &d_p, &v_rc);
  const int rad_dims[3] = {d_w, d_r, d_i}, force_dims[4] = {d_c, d_w, d_h, d_i};
  nc_def_var(id, "added_mass", NC_DOUBLE, 3, rad_dims, &v_a);
  nc_def_var(id, "radiation_damping", NC_DOUBLE, 3, rad_dims, &v_b);
  nc_def_var(id, "Froude_Krylov_force", NC_DOUBLE, 4, force_dims, &v_fk);
  nc_def_var(id, "diffraction_force", NC_DOUBLE, 4, force_dims, &v_d);
  nc_put_var_double(id, v_w, db.omega.data());
  nc_put_var_double(id, v_h, db.heading.data());
  const char* dofs[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  const char* parts[2] = {"re", "im"};
  nc_put_var_string(id, v_r, dofs);
  nc_put_var_string(id, v_i, dofs);
  nc_put_var_string(id, v_c, parts);
  const double inf = INFINITY;
  nc_put_var_double(id, v_rho, &db.density);
  nc_put_var_double(id, v_g, &db.gravity);
  nc_put_var_double(id, v_depth, &inf);
  nc_put_var_double(id, v_rc, db.bodies[0].reference_point.data());
  std::vector<double> a(nw * 36), b(nw * 36), fk(2 * nw * nh * 6), d(fk.size());
  for (std::size_t w = 0; w < nw; ++w)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        a[(w * 6 + r) * 6 + c] = db.added_mass[w](c, r);  // [radiating][influenced] = A(influenced, radiating)
        b[(w * 6 + r) * 6 + c] = db.damping[w](c, r);
      }
  for (int p = 0; p < 2; ++p)
    for (std::size_t w = 0; w < nw; ++w)
      for (std::size_t h = 0; h < nh; ++h)
        for (int c = 0; c < 6; ++c) {
          const std::size_t k = ((p * nw + w) * nh + h) * 6 + c;
          const Complex x = db.froude_krylov[h][w][c], y = db.diffraction[h][w][c];
          fk[k] = p == 0 ? x.real() : x.imag();
          d[k] = p == 0 ? y.real() : y.imag();
        }
  nc_put_var_double(id, v_a, a.data());
  nc_put_var_double(id, v_b, b.data());
  nc_put_var_double(id, v_fk, fk.data());
  nc_put_var_double(id, v_d, d.data());
  nc_close(id);
}

}  // namespace

TEST(DbRoundTrip, PanelSolverThroughEveryWriterAndReader) {
  const std::string dir = test::scratchDir("db_round_trip");
  const MultiBodyDatabase solved = solvedCylinder();
  saveMultiBodyDatabase(solved, dir + "/cyl.json");
  expectSame(solved, loadMultiBodyDatabase(dir + "/cyl.json"), 0.0, "JSON (bit-exact)");
  saveMultiBodyDatabase(solved, dir + "/cyl.h5");
  expectSame(solved, loadMultiBodyDatabase(dir + "/cyl.h5"), 1e-14, "BEMIO");
  writeAsCapytaine(solved, dir + "/cyl.nc");
  expectSame(solved, loadMultiBodyDatabase(dir + "/cyl.nc"), 1e-14, "Capytaine NetCDF4");
  // Two bodies (the solved one and a copy with coupling blocks) through JSON and BEMIO.
  MultiBodyDatabase two = solved;
  two.bodies.push_back(solved.bodies[0]);
  two.bodies[1].name = "copy";
  two.bodies[1].reference_point = Vec3(30, 0, -0.3);
  auto grow = [](Eigen::MatrixXd& m) {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(12, 12);
    g.topLeftCorner(6, 6) = m;
    g.bottomRightCorner(6, 6) = m;
    g.topRightCorner(6, 6) = 0.01 * m;
    g.bottomLeftCorner(6, 6) = 0.01 * m.transpose();
    m = g;
  };
  for (auto& m : two.added_mass) grow(m);
  for (auto& m : two.damping) grow(m);
  grow(two.added_mass_inf);
  grow(two.added_mass_zero);
  for (auto* t : {&two.excitation, &two.froude_krylov, &two.diffraction})
    for (auto& row : *t)
      for (auto& v : row) {
        Eigen::VectorXcd g(12);
        g << v, 0.5 * v;
        v = g;
      }
  two.rao.clear();
  saveMultiBodyDatabase(two, dir + "/two.json");
  const MultiBodyDatabase two_json = loadMultiBodyDatabase(dir + "/two.json");
  expectSame(two, two_json, 0.0, "two bodies, JSON");
  EXPECT_EQ(two_json.bodies[1].name, "copy");
  EXPECT_EQ(two_json.added_mass[1](2, 8), two.added_mass[1](2, 8));
  saveMultiBodyDatabase(two, dir + "/two.h5");
  const MultiBodyDatabase two_h5 = loadMultiBodyDatabase(dir + "/two.h5");
  expectSame(two, two_h5, 1e-14, "two bodies, BEMIO");
  EXPECT_EQ(two_h5.bodies[1].reference_point, Vec3(30, 0, -0.3));
}

TEST(DbCli, InfoConvertAndErrors) {
  const std::string dir = test::scratchDir("db_cli");
  const MultiBodyDatabase solved = solvedCylinder();
  writeAsCapytaine(solved, dir + "/cyl.nc");
  auto r = test::runCli("db info " + dir + "/cyl.nc");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frequencies   3 (0.6 .. 2 rad/s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("headings      2 (0 .. 45 deg)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reference point (0, 0, -0.3) m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("A(inf)"), std::string::npos) << r.output;  // Capytaine file without omega = inf: missing
  r = test::runCli("db convert " + dir + "/cyl.nc " + dir + "/cyl.json --density 1000");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const MultiBodyDatabase back = loadMultiBodyDatabase(dir + "/cyl.json");
  EXPECT_EQ(back.density, 1000.0);
  EXPECT_NEAR(back.added_mass[0](2, 2), solved.added_mass[0](2, 2) * 1000.0 / solved.density,
              1e-12 * std::abs(solved.added_mass[0](2, 2)));
  r = test::runCli("db convert " + dir + "/cyl.nc " + dir + "/cyl.txt");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("unknown extension '.txt'"), std::string::npos) << r.output;
  r = test::runCli("db info " + dir + "/missing.nc");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("missing.nc' not found"), std::string::npos) << r.output;
  // plot: without a usable interpreter the command says what it needs.
  r = test::runCli("db plot " + dir + "/cyl.json --out " + dir + "/plots --python /nonexistent/python3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("needs /nonexistent/python3 with matplotlib"), std::string::npos) << r.output;
}

TEST(DbCli, PlotWritesPngs) {
  if (std::system("python3 -c 'import matplotlib' >/dev/null 2>&1") != 0 &&
      std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no python3 with matplotlib";
  const std::string dir = test::scratchDir("db_plot");
  saveMultiBodyDatabase(solvedCylinder(), dir + "/cyl.json");
  const auto r = test::runCli("db plot " + dir + "/cyl.json --out " + dir + "/png");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"cyl_added_mass.png", "cyl_damping.png", "cyl_excitation.png"})
    EXPECT_GT(std::filesystem::file_size(dir + "/png/" + f), 1000u) << f;
}

TEST(MeshTransformCli, TranslatedHullGivesTheRightVolumeAndWarnsWhenSubmerged) {
  const std::string dir = test::scratchDir("mesh_transform_cli");
  // A box 2 x 2 x 2 m about its centre, as a CAD or WEC-Sim STL gives a hull about its CG.
  TriangleMesh box = makeBox(2.0, 2.0, 1.0, 1.0, 4, 4, 4);  // z from -1 to 1
  saveObj(box, dir + "/box.obj");
  // As given the box is half submerged: 4 m^3. Moved down by 0.5 m: 6 m^3; rotated by 90 deg
  // in roll the box is the same; scaled by 0.5 and moved down 0.25 m: 0.75 * 1 = 0.75 m^3.
  auto volume = [&](const std::string& args) {
    const auto r = test::runCli("hydrostatics " + dir + "/box.obj --json " + args);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto p = r.output.find("\"volume\":");
    return p == std::string::npos ? -1.0 : std::stod(r.output.substr(p + 9));
  };
  EXPECT_NEAR(volume(""), 4.0, 1e-9);
  EXPECT_NEAR(volume("--translate 0,0,-0.5"), 6.0, 1e-9);
  EXPECT_NEAR(volume("--translate 0,0,-0.5 --rotate 90,0,0"), 6.0, 1e-9);
  EXPECT_NEAR(volume("--scale 0.5 --translate 0,0,-0.25"), 0.75, 1e-9);
  // Entirely submerged: a warning that says so.
  auto r = test::runCli("mesh check " + dir + "/box.obj --translate 0,0,-3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("entirely submerged"), std::string::npos) << r.output;
  // A displacement far from the given mass.
  r = test::runCli("mesh check " + dir + "/box.obj --mass 400");
  EXPECT_NE(r.output.find("displaces 4100 kg at z = 0 but its mass is 400 kg"), std::string::npos) << r.output;
  r = test::runCli("hydrostatics " + dir + "/box.obj --translate 0,x,0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--translate"), std::string::npos) << r.output;
}

TEST(SceneDatabaseObject, BodyOfAMultiBodyFileAndMeshTransform) {
  const std::string dir = test::scratchDir("scene_database_object");
  // The two-body database of the round trip: body 2 ('copy') is named by the scene.
  MultiBodyDatabase two = solvedCylinder();
  two.bodies.push_back(two.bodies[0]);
  two.bodies[1].name = "copy";
  for (auto* v : {&two.added_mass, &two.damping})
    for (auto& m : *v) {
      Eigen::MatrixXd g = Eigen::MatrixXd::Zero(12, 12);
      g.topLeftCorner(6, 6) = m;
      g.bottomRightCorner(6, 6) = 2.0 * m;
      m = g;
    }
  for (auto* m : {&two.added_mass_inf, &two.added_mass_zero}) {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(12, 12);
    g.topLeftCorner(6, 6) = *m;
    g.bottomRightCorner(6, 6) = 2.0 * *m;
    *m = g;
  }
  for (auto* t : {&two.excitation, &two.froude_krylov, &two.diffraction})
    for (auto& row : *t)
      for (auto& v : row) {
        Eigen::VectorXcd g(12);
        g << v, v;
        v = g;
      }
  two.rao.clear();
  saveMultiBodyDatabase(two, dir + "/two.json");
  auto scene = [&](const std::string& database) {
    return R"({"bodies": [{"name": "b", "mesh": {"generator": "cylinder", "radius": 1, "draft": 1, "translate": [0, 0, -0.25]},
               "mass": 2000, "cg": [0, 0, -0.5], "database": )" +
           database + R"(}]})";
  };
  const SceneDef def = parseScene(scene(R"({"file": ")" + dir + R"(/two.json", "body": 2, "density": 1000, "depth": "inf"})"), "s");
  ASSERT_EQ(def.bodies.size(), 1u);
  EXPECT_EQ(def.bodies[0].database_body, 2);
  EXPECT_EQ(def.bodies[0].database_overrides.density, 1000.0);
  EXPECT_EQ(def.bodies[0].mesh.translate, Vec3(0, 0, -0.25));
  Vec3 lo, hi;
  buildMesh(def.bodies[0].mesh).boundingBox(lo, hi);
  EXPECT_NEAR(lo.z(), -1.25, 1e-12);  // the keel at draft 1 moved down 0.25 m
  EXPECT_NEAR(hi.z(), 0.25, 1e-12);   // the deck at freeboard 0.5
  // Without `body`, a file of two bodies is refused by name when the simulation loads it.
  const std::string e = test::errorOf([&] {
    Simulation sim(parseScene(scene(R"({"file": ")" + dir + R"(/two.json"})"), "s"));
  });
  EXPECT_NE(e.find("2 bodies (1 'cyl', 2 'copy')"), std::string::npos) << e;
  EXPECT_NE(test::errorOf([&] { parseScene(scene(R"({"file": "x.json", "body": 0})"), "s"); }).find("body"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] { parseScene(scene(R"({"file": "x.json", "bdy": 1})"), "s"); }).find("bdy"),
            std::string::npos);
}
