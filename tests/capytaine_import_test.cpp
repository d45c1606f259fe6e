// Capytaine datasets (plugin/src/core/database/capytaine_import.cpp), written here with netCDF-C the
// way Capytaine's separate_complex_values(dataset).to_netcdf() writes them: NetCDF3 classic (string
// coordinates as character arrays with a string-length dimension) and NetCDF4 (NC_STRING), the
// complex parts along a 'complex' dimension put first by xarray's concat, two bodies with dof
// names "float__Heave", a NaN row at the lowest frequency, the infinite-frequency row, and the
// rotation centre per body.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "test_support.h"

using namespace bhydro;

namespace {

using test::errorOf;

void ok(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

struct NcOut {
  int id = -1;
  bool classic;
  std::map<std::string, int> dims;
  NcOut(const std::string& path, bool netcdf3) : classic(netcdf3) {
    ok(nc_create(path.c_str(), netcdf3 ? NC_CLOBBER : (NC_CLOBBER | NC_NETCDF4), &id));
  }
  ~NcOut() { nc_close(id); }
  void dim(const std::string& name, std::size_t len) { ok(nc_def_dim(id, name.c_str(), len, &dims[name])); }
  int var(const std::string& name, nc_type t, const std::vector<std::string>& d) {
    std::vector<int> ids;
    for (const auto& n : d) ids.push_back(dims.at(n));
    int v;
    ok(nc_def_var(id, name.c_str(), t, int(ids.size()), ids.data(), &v));
    return v;
  }
};

// The values the test expects back: A_ij (force i due to motion j, 12 x 12 for two bodies).
double addedMass(int i, int j, double w) { return 1000.0 * (i + 1) + (j + 1) + w; }
double damping(int i, int j, double w) { return 10.0 * (i + 1) + 0.1 * (j + 1) + w; }
Complex diffraction(int i, int h, double w) { return Complex(i + 1 + w, h + 10 * w); }
Complex froudeKrylov(int i, int h, double w) { return Complex(2 * (i + 1), -(h + w)); }

const char* kDofs[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

// omega: NaN row first (file index 0, a frequency Capytaine failed at), then 1.0, inf, 0.5.
// The dofs are listed heave-first to check the name mapping.
void writeTwoBodies(const std::string& path, bool netcdf3) {
  const std::vector<double> omega = {0.1, 1.0, INFINITY, 0.5};
  const std::vector<double> dirs = {kPi / 2, 0.0};
  const int order[6] = {2, 0, 1, 3, 4, 5};
  std::vector<std::string> labels;
  std::vector<int> slot;  // label index -> generalised dof 6 b + i
  for (int b = 0; b < 2; ++b)
    for (int k : order) {
      labels.push_back(std::string(b ? "spar" : "float") + "__" + kDofs[k]);
      slot.push_back(6 * b + k);
    }
  NcOut f(path, netcdf3);
  f.dim("omega", omega.size());
  f.dim("wave_direction", dirs.size());
  f.dim("radiating_dof", 12);
  f.dim("influenced_dof", 12);
  f.dim("complex", 2);
  f.dim("body", 2);
  f.dim("point", 3);
  if (netcdf3) {
    f.dim("string12", 12);
    f.dim("string2", 2);
  }
  const int v_omega = f.var("omega", NC_DOUBLE, {"omega"});
  const int v_dir = f.var("wave_direction", NC_DOUBLE, {"wave_direction"});
  const int v_rad = netcdf3 ? f.var("radiating_dof", NC_CHAR, {"radiating_dof", "string12"}) : f.var("radiating_dof", NC_STRING, {"radiating_dof"});
  const int v_inf = netcdf3 ? f.var("influenced_dof", NC_CHAR, {"influenced_dof", "string12"}) : f.var("influenced_dof", NC_STRING, {"influenced_dof"});
  const int v_cpx = netcdf3 ? f.var("complex", NC_CHAR, {"complex", "string2"}) : f.var("complex", NC_STRING, {"complex"});
  const int v_rho = f.var("rho", NC_DOUBLE, {});
  const int v_g = f.var("g", NC_DOUBLE, {});
  const int v_h = f.var("water_depth", NC_DOUBLE, {});
  const int v_a = f.var("added_mass", NC_DOUBLE, {"omega", "radiating_dof", "influenced_dof"});
  const int v_b = f.var("radiation_damping", NC_DOUBLE, {"omega", "radiating_dof", "influenced_dof"});
  const int v_d = f.var("diffraction_force", NC_DOUBLE, {"complex", "omega", "wave_direction", "influenced_dof"});
  const int v_fk = f.var("Froude_Krylov_force", NC_DOUBLE, {"complex", "omega", "wave_direction", "influenced_dof"});
  const int v_k = f.var("hydrostatic_stiffness", NC_DOUBLE, {"influenced_dof", "radiating_dof"});
  const int v_rc = f.var("rotation_center", NC_DOUBLE, {"body", "point"});
  if (netcdf3) ok(nc_enddef(f.id));
  ok(nc_put_var_double(f.id, v_omega, omega.data()));
  ok(nc_put_var_double(f.id, v_dir, dirs.data()));
  auto strings = [&](int v, const std::vector<std::string>& s, std::size_t width) {
    if (netcdf3) {
      std::vector<char> buf(s.size() * width, '\0');
      for (std::size_t k = 0; k < s.size(); ++k) std::copy(s[k].begin(), s[k].end(), buf.begin() + k * width);
      ok(nc_put_var_text(f.id, v, buf.data()));
    } else {
      std::vector<const char*> p;
      for (const auto& x : s) p.push_back(x.c_str());
      ok(nc_put_var_string(f.id, v, p.data()));
    }
  };
  strings(v_rad, labels, 12);
  strings(v_inf, labels, 12);
  strings(v_cpx, {"re", "im"}, 2);
  const double rho = 1023.0, g = 9.8, h = INFINITY;
  ok(nc_put_var_double(f.id, v_rho, &rho));
  ok(nc_put_var_double(f.id, v_g, &g));
  ok(nc_put_var_double(f.id, v_h, &h));
  std::vector<double> a(omega.size() * 144), b(a.size());
  for (std::size_t k = 0; k < omega.size(); ++k)
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c) {
        const double w = std::isinf(omega[k]) ? 100.0 : omega[k];
        a[(k * 12 + r) * 12 + c] = k == 0 ? NAN : addedMass(slot[c], slot[r], w);
        b[(k * 12 + r) * 12 + c] = k == 0 ? NAN : damping(slot[c], slot[r], w);
      }
  ok(nc_put_var_double(f.id, v_a, a.data()));
  ok(nc_put_var_double(f.id, v_b, b.data()));
  std::vector<double> d(2 * omega.size() * 2 * 12), fk(d.size());
  for (int part = 0; part < 2; ++part)
    for (std::size_t k = 0; k < omega.size(); ++k)
      for (int hh = 0; hh < 2; ++hh)
        for (int c = 0; c < 12; ++c) {
          const std::size_t i = ((part * omega.size() + k) * 2 + hh) * 12 + c;
          const double w = std::isinf(omega[k]) ? 100.0 : omega[k];
          const Complex x = diffraction(slot[c], hh, w), y = froudeKrylov(slot[c], hh, w);
          d[i] = part == 0 ? x.real() : x.imag();
          fk[i] = part == 0 ? y.real() : y.imag();
        }
  ok(nc_put_var_double(f.id, v_d, d.data()));
  ok(nc_put_var_double(f.id, v_fk, fk.data()));
  std::vector<double> kh(144, 0.0);
  kh[0 * 12 + 0] = 3e5;  // (float heave, float heave): label 0 is float__Heave
  kh[6 * 12 + 6] = 4e4;  // (spar heave, spar heave)
  ok(nc_put_var_double(f.id, v_k, kh.data()));
  const double rc[6] = {0, 0, -0.72, 0, 0, -21.29};
  ok(nc_put_var_double(f.id, v_rc, rc));
}

}  // namespace

TEST(CapytaineImport, ReadsNetcdf3AndNetcdf4WithTwoBodies) {
  const std::string dir = test::scratchDir("capytaine_two_bodies");
  for (bool netcdf3 : {true, false}) {
    const std::string path = dir + (netcdf3 ? "/rm3_nc3.nc" : "/rm3_nc4.nc");
    writeTwoBodies(path, netcdf3);
    SCOPED_TRACE(path);
    const MultiBodyDatabase db = loadMultiBodyDatabase(path);
    EXPECT_EQ(db.density, 1023.0);
    EXPECT_EQ(db.gravity, 9.8);
    EXPECT_TRUE(std::isinf(db.depth));
    ASSERT_EQ(db.bodyCount(), 2u);
    EXPECT_EQ(db.bodies[0].name, "float");
    EXPECT_EQ(db.bodies[1].name, "spar");
    EXPECT_EQ(db.bodies[1].reference_point, Vec3(0, 0, -21.29));
    // The NaN frequency is dropped, with a warning that names it.
    ASSERT_EQ(db.omega.size(), 2u);
    EXPECT_EQ(db.omega[0], 0.5);
    EXPECT_EQ(db.omega[1], 1.0);
    ASSERT_EQ(db.warnings.size(), 1u);
    EXPECT_NE(db.warnings[0].find("omega = 0.1 rad/s"), std::string::npos) << db.warnings[0];
    // A_ij with the interaction blocks: float heave (2) due to spar heave (8) and back.
    EXPECT_EQ(db.added_mass[0](2, 8), addedMass(2, 8, 0.5));
    EXPECT_EQ(db.added_mass[1](8, 2), addedMass(8, 2, 1.0));
    EXPECT_EQ(db.damping[1](10, 3), damping(10, 3, 1.0));
    ASSERT_TRUE(db.has_added_mass_inf);
    EXPECT_EQ(db.added_mass_inf(7, 1), addedMass(7, 1, 100.0));
    // Headings sorted (0, pi/2: file order 1, 0); complex parts by the 'complex' coordinate.
    EXPECT_EQ(db.heading[0], 0.0);
    EXPECT_EQ(db.diffraction[0][0][8], diffraction(8, 1, 0.5));
    EXPECT_EQ(db.froude_krylov[1][1][5], froudeKrylov(5, 0, 1.0));
    EXPECT_EQ(db.excitation[0][1][2], diffraction(2, 1, 1.0) + froudeKrylov(2, 1, 1.0));
    EXPECT_EQ(db.bodies[0].hydrostatic_stiffness(2, 2), 3e5);
    EXPECT_EQ(db.bodies[1].hydrostatic_stiffness(2, 2), 4e4);
    // Where one body is wanted, the file's two must be told apart.
    const std::string e = errorOf([&] { loadDatabase(path); });
    EXPECT_NE(e.find("2 bodies (1 'float', 2 'spar')"), std::string::npos) << e;
    const HydroDatabase spar = selectBody(db, 2);
    EXPECT_EQ(spar.added_mass[0](2, 2), addedMass(8, 8, 0.5));
    EXPECT_EQ(spar.reference_point, Vec3(0, 0, -21.29));
  }
}

TEST(CapytaineImport, MalformedFilesNameTheVariableAndValue) {
  const std::string dir = test::scratchDir("capytaine_errors");
  // Not NetCDF at all.
  test::writeFile(dir + "/text.nc", "hello\n");
  std::string e = errorOf([&] { readCapytaine(dir + "/text.nc"); });
  EXPECT_NE(e.find("text.nc': cannot be opened as NetCDF"), std::string::npos) << e;
  // A dof name that is not a rigid-body dof.
  {
    NcOut f(dir + "/bad_dof.nc", false);
    f.dim("omega", 1);
    f.dim("radiating_dof", 1);
    f.dim("influenced_dof", 1);
    const int v_o = f.var("omega", NC_DOUBLE, {"omega"});
    const int v_r = f.var("radiating_dof", NC_STRING, {"radiating_dof"});
    const int v_i = f.var("influenced_dof", NC_STRING, {"influenced_dof"});
    f.var("added_mass", NC_DOUBLE, {"omega", "radiating_dof", "influenced_dof"});
    const double w = 1.0;
    ok(nc_put_var_double(f.id, v_o, &w));
    const char* s[1] = {"Heaving"};
    ok(nc_put_var_string(f.id, v_r, s));
    ok(nc_put_var_string(f.id, v_i, s));
  }
  e = errorOf([&] { readCapytaine(dir + "/bad_dof.nc"); });
  EXPECT_NE(e.find("variable 'radiating_dof': dof 'Heaving' is not one of Surge"), std::string::npos) << e;
  // The six dofs but no added mass.
  {
    NcOut f(dir + "/no_am.nc", true);
    f.dim("omega", 1);
    f.dim("radiating_dof", 6);
    f.dim("influenced_dof", 6);
    f.dim("string5", 5);
    const int v_o = f.var("omega", NC_DOUBLE, {"omega"});
    const int v_r = f.var("radiating_dof", NC_CHAR, {"radiating_dof", "string5"});
    const int v_i = f.var("influenced_dof", NC_CHAR, {"influenced_dof", "string5"});
    ok(nc_enddef(f.id));
    const double w = 1.0;
    ok(nc_put_var_double(f.id, v_o, &w));
    std::vector<char> buf(30, '\0');
    for (int k = 0; k < 6; ++k) std::copy(kDofs[k], kDofs[k] + std::strlen(kDofs[k]), buf.begin() + 5 * k);
    ok(nc_put_var_text(f.id, v_r, buf.data()));
    ok(nc_put_var_text(f.id, v_i, buf.data()));
  }
  e = errorOf([&] { readCapytaine(dir + "/no_am.nc"); });
  EXPECT_NE(e.find("variable 'added_mass': not found"), std::string::npos) << e;
}
