// Capytaine datasets (Capytaine documentation, "Saving the dataset":
// capytaine.io.xarray.separate_complex_values(dataset).to_netcdf(path); docs/file-formats.md#capytaine),
// read through netCDF-C, which opens NetCDF3 classic (xarray's default without netCDF4-python,
// and what scipy writes) and NetCDF4 (HDF5) files alike. Dimensions and coordinates by name:
//   omega [Nw] rad/s (may hold 0 and inf; NaN rows are dropped with a warning), wave_direction [Nh]
//   rad, radiating_dof / influenced_dof: "Surge" ... "Yaw", or "body__Heave" for several bodies
//   (NC_STRING in NetCDF4, a char array with a string-length dimension in NetCDF3), complex
//   ["re", "im"]; g, rho, water_depth scalars (inf or 0 for deep water);
//   added_mass, radiation_damping (omega, radiating_dof, influenced_dof): A_ij is the force on the
//   influenced dof i due to the radiating dof j;
//   diffraction_force, Froude_Krylov_force [, excitation_force] (omega, wave_direction,
//   influenced_dof, complex) in any order of dimensions;
//   hydrostatic_stiffness, inertia_matrix (influenced_dof, radiating_dof) optional;
//   rotation_center (optional: variable [3] or [body, 3], or a global attribute): the point the
//   moments are about.
// The frequency dimension may be named omega, freq, period, wavenumber or wavelength (Capytaine 2
// keeps `omega` as a coordinate along it).
// Capytaine uses exp(-i w t) and the incident wave exp(i k (x cos b + y sin b)), like
// bullet-hydro: values are taken as they are.
#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/database_limits.h"
#include "bhydro/error.h"
#include "bhydro/memory_readers.h"
#include "h5_util.h"
#include "isolated_read.h"
#include "netcdf3_header.h"
#include "text_util.h"

namespace bhydro {
namespace {

class NcFile {
 public:
  explicit NcFile(const std::string& path) : path_(path) {
    {
      // A NetCDF3 header's counts against the file's size before netCDF-C allocates for them
      // (netcdf3_header.h).
      std::ifstream in(path, std::ios::binary);
      char magic[3] = {};
      in.read(magic, 3);
      if (in.gcount() == 3 && std::string(magic, 3) == "CDF") {
        in.seekg(0);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        checkNetcdf3Header(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path);
      }
    }
    const int status = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (status != NC_NOERR)
      throw Error("Capytaine file '" + path + "': cannot be opened as NetCDF (" + nc_strerror(status) + ")");
  }
  // The bytes of a file held in memory (netCDF-C's nc_open_mem, NetCDF3 or NetCDF4: it reads
  // them in place, so `bytes` must outlive this object); `name` stands for the path in errors.
  NcFile(const std::string& name, const std::string& bytes) : path_(name) {
    if (bytes.empty()) throw Error("Capytaine file '" + name + "': cannot be opened as NetCDF (the file is empty)");
    checkNetcdf3Header(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), name);
    h5::keepFreedMetadataForReuse();  // a NetCDF4 file is an HDF5 file: one cache for many reads
    const int status = nc_open_mem(name.c_str(), NC_NOWRITE, bytes.size(), const_cast<char*>(bytes.data()), &id_);
    if (status != NC_NOERR)
      throw Error("Capytaine file '" + name + "': cannot be opened as NetCDF (" + nc_strerror(status) + ")");
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  [[noreturn]] void fail(const std::string& var, const std::string& what) const {
    throw Error("Capytaine file '" + path_ + "', variable '" + var + "': " + what);
  }
  bool has(const std::string& var) const {
    int v;
    return nc_inq_varid(id_, var.c_str(), &v) == NC_NOERR;
  }
  int var(const std::string& name) const {
    int v;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) fail(name, "not found");
    return v;
  }
  // The dimension ids of a variable, in order.
  std::vector<int> dimIds(const std::string& name) const {
    const int v = var(name);
    int n = 0;
    nc_inq_varndims(id_, v, &n);
    std::vector<int> ids(static_cast<std::size_t>(n));
    if (n > 0) nc_inq_vardimid(id_, v, ids.data());
    return ids;
  }
  std::vector<std::string> dims(const std::string& name) const {
    std::vector<std::string> out;
    for (int d : dimIds(name)) {
      char buf[NC_MAX_NAME + 1] = {0};
      nc_inq_dimname(id_, d, buf);
      out.emplace_back(buf);
    }
    return out;
  }
  std::vector<std::size_t> shape(const std::string& name) const {
    std::vector<std::size_t> out;
    for (int d : dimIds(name)) {
      std::size_t len = 0;
      nc_inq_dimlen(id_, d, &len);
      out.push_back(len);
    }
    return out;
  }
  // The number of values a variable holds, refused before anything is sized from it when it
  // exceeds limits::kMaxDatabaseValues (a fuzzed NetCDF4 file declared 12.9 billion values for
  // `rotation_center`, 103 GB) or when the product of its dimensions overflows.
  std::size_t checkedValueCount(const std::string& name, const std::vector<std::size_t>& dims) const {
    std::size_t count = 1;
    std::string dims_text;
    for (auto n : dims) {
      dims_text += (dims_text.empty() ? "" : " x ") + std::to_string(n);
      if (n != 0 && count > limits::kMaxDatabaseValues / n) count = limits::kMaxDatabaseValues + 1;
      else count *= n;
    }
    if (count > limits::kMaxDatabaseValues)
      fail(name, "declares " + dims_text + " values, more than the " + std::to_string(limits::kMaxDatabaseValues) +
                     " a database array may hold (docs/file-formats.md, Limits)");
    return count;
  }
  std::vector<double> doubles(const std::string& name) const {
    const int v = var(name);
    nc_type t;
    nc_inq_vartype(id_, v, &t);
    if (t == NC_CHAR || t == NC_STRING) fail(name, "holds text, expected numbers");
    std::vector<double> out(checkedValueCount(name, shape(name)));
    const int status = nc_get_var_double(id_, v, out.data());
    if (status != NC_NOERR) fail(name, std::string("cannot be read as numbers (") + nc_strerror(status) + ")");
    return out;
  }
  // A 1-D string coordinate: NC_STRING (NetCDF4) or a 2-D NC_CHAR array (NetCDF3).
  std::vector<std::string> strings(const std::string& name) const {
    const int v = var(name);
    nc_type t;
    nc_inq_vartype(id_, v, &t);
    const auto sh = shape(name);
    checkedValueCount(name, sh);
    std::vector<std::string> out;
    if (t == NC_STRING) {
      if (sh.size() != 1) fail(name, "expected a 1-D string array");
      std::vector<char*> p(sh[0], nullptr);
      if (nc_get_var_string(id_, v, p.data()) != NC_NOERR) fail(name, "cannot read its strings");
      for (char* s : p) out.emplace_back(s ? s : "");
      nc_free_string(p.size(), p.data());
    } else if (t == NC_CHAR) {
      if (sh.size() != 2) fail(name, "expected a 2-D character array (strings, length)");
      std::vector<char> buf(sh[0] * sh[1]);
      if (nc_get_var_text(id_, v, buf.data()) != NC_NOERR) fail(name, "cannot read its characters");
      for (std::size_t k = 0; k < sh[0]; ++k) {
        std::string s(buf.data() + k * sh[1], sh[1]);
        s = s.substr(0, s.find('\0'));
        out.push_back(s);
      }
    } else {
      fail(name, "expected strings");
    }
    return out;
  }
  double scalar(const std::string& name, double fallback) const {
    if (has(name)) {
      const auto v = doubles(name);
      if (v.size() != 1) fail(name, "expected a scalar, found " + std::to_string(v.size()) + " values");
      return v[0];
    }
    double a;
    if (nc_get_att_double(id_, NC_GLOBAL, name.c_str(), &a) == NC_NOERR) return a;
    return fallback;
  }
  bool globalVector(const std::string& name, std::vector<double>& out) const {
    std::size_t len = 0;
    if (nc_inq_attlen(id_, NC_GLOBAL, name.c_str(), &len) != NC_NOERR || len == 0) return false;
    nc_type t;
    nc_inq_atttype(id_, NC_GLOBAL, name.c_str(), &t);
    if (t == NC_CHAR || t == NC_STRING) return false;
    out.resize(len);
    return nc_get_att_double(id_, NC_GLOBAL, name.c_str(), out.data()) == NC_NOERR;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int id_ = -1;
};

// An N-dimensional variable with named axes.
struct Variable {
  std::string name;
  std::vector<std::size_t> shape;
  std::vector<std::string> axes;
  std::vector<double> data;
  int axis(const std::string& a) const {
    for (std::size_t k = 0; k < axes.size(); ++k)
      if (axes[k] == a) return static_cast<int>(k);
    return -1;
  }
  double at(const std::map<std::string, std::size_t>& idx) const {
    std::size_t off = 0;
    for (std::size_t k = 0; k < shape.size(); ++k) {
      auto it = idx.find(axes[k]);
      off = off * shape[k] + (it == idx.end() ? 0 : it->second);
    }
    return data[off];
  }
};

Variable readVariable(const NcFile& f, const std::string& name, const std::vector<std::string>& expected_axes) {
  Variable v;
  v.name = name;
  v.shape = f.shape(name);
  v.axes = f.dims(name);
  v.data = f.doubles(name);
  for (const auto& a : expected_axes)
    if (v.axis(a) < 0) f.fail(name, "lacks the dimension '" + a + "'");
  for (std::size_t k = 0; k < v.axes.size(); ++k) {
    const bool known = std::find(expected_axes.begin(), expected_axes.end(), v.axes[k]) != expected_axes.end();
    if (!known && v.shape[k] != 1) f.fail(name, "has an unsupported dimension '" + v.axes[k] + "'");
  }
  return v;
}

int dofIndex(std::string name) {
  name = text::lower(name);
  static const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i)
    if (name == names[i]) return i;
  return -1;
}

// "float__Heave" -> ("float", 2); "Heave" -> ("", 2).
struct Dof {
  std::string body;
  int dof = -1;
};
Dof parseDof(const std::string& label) {
  const auto p = label.rfind("__");
  if (p == std::string::npos) return {"", dofIndex(label)};
  return {label.substr(0, p), dofIndex(label.substr(p + 2))};
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

// The reader proper, of an open file (on disk or in memory); readCapytaine runs it in a child
// process first (isolated_read.h).
MultiBodyDatabase readCapytaineFile(const NcFile& f, const std::string& path) {
  MultiBodyDatabase db;
  db.source = path;
  db.density = f.scalar("rho", kDefaultDensity);
  db.gravity = f.scalar("g", kDefaultGravity);
  const double depth = f.scalar("water_depth", kInfiniteDepth);
  db.depth = (std::isinf(depth) || !(depth > 0)) ? kInfiniteDepth : depth;

  // ---- bodies and dofs, from the labels ----
  auto labels = [&](const char* var) {
    std::vector<Dof> dofs;
    for (const auto& s : f.strings(var)) {
      const Dof d = parseDof(s);
      if (d.dof < 0) f.fail(var, "dof '" + s + "' is not one of Surge, Sway, Heave, Roll, Pitch, Yaw (generalised modes are not read)");
      dofs.push_back(d);
    }
    return dofs;
  };
  const auto rad = labels("radiating_dof"), inf = labels("influenced_dof");
  std::vector<std::string> names;
  for (const auto& d : rad)
    if (std::find(names.begin(), names.end(), d.body) == names.end()) names.push_back(d.body);
  const std::size_t B = names.size();
  auto slot = [&](const Dof& d, const char* var) {
    const auto it = std::find(names.begin(), names.end(), d.body);
    if (it == names.end()) f.fail(var, "names body '" + d.body + "' that radiating_dof lacks");
    return static_cast<Eigen::Index>(6 * (it - names.begin()) + d.dof);
  };
  std::vector<Eigen::Index> rad_slot, inf_slot;
  for (const auto& d : rad) rad_slot.push_back(slot(d, "radiating_dof"));
  for (const auto& d : inf) inf_slot.push_back(slot(d, "influenced_dof"));
  for (const auto* s : {&rad_slot, &inf_slot})
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(6 * B); ++k)
      if (std::find(s->begin(), s->end(), k) == s->end())
        f.fail(s == &rad_slot ? "radiating_dof" : "influenced_dof",
               "lacks the dof " + std::to_string(k % 6 + 1) + " of body '" + names[k / 6] + "'");
  const Eigen::Index n = static_cast<Eigen::Index>(6 * B);
  for (std::size_t b = 0; b < B; ++b) {
    MultiBodyDatabase::Body body;
    body.name = names[b].empty() ? "body1" : names[b];
    db.bodies.push_back(body);
  }

  // ---- the frequency axis ----
  std::string freq_dim;
  {
    const auto axes = f.dims("added_mass");
    for (const char* cand : {"omega", "freq", "period", "wavenumber", "wavelength"})
      if (std::find(axes.begin(), axes.end(), cand) != axes.end()) freq_dim = cand;
    if (freq_dim.empty()) f.fail("added_mass", "has no frequency dimension (omega, freq, period, wavenumber or wavelength)");
  }
  const std::vector<double> omega_all = f.doubles("omega");
  if (f.dims("omega").size() != 1 || f.dims("omega")[0] != freq_dim)
    f.fail("omega", "is not a coordinate along the frequency dimension '" + freq_dim + "'");

  const Variable A = readVariable(f, "added_mass", {freq_dim, "radiating_dof", "influenced_dof"});
  const Variable Bv = readVariable(f, "radiation_damping", {freq_dim, "radiating_dof", "influenced_dof"});
  auto matrix = [&](const Variable& v, std::size_t iw) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t r = 0; r < rad.size(); ++r)
      for (std::size_t c = 0; c < inf.size(); ++c)
        m(inf_slot[c], rad_slot[r]) = v.at({{freq_dim, iw}, {"radiating_dof", r}, {"influenced_dof", c}});
    return m;
  };
  // NaN rows (Capytaine's failed or skipped frequencies) are dropped with a warning.
  std::vector<std::size_t> finite;
  std::vector<double> dropped;
  for (std::size_t k = 0; k < omega_all.size(); ++k) {
    const double w = omega_all[k];
    const bool nan_row = std::isnan(w) || !matrix(A, k).allFinite() || !matrix(Bv, k).allFinite();
    if (nan_row) {
      dropped.push_back(w);
      continue;
    }
    if (std::isinf(w)) {
      db.has_added_mass_inf = true;
      db.added_mass_inf = matrix(A, k);
    } else if (w == 0.0) {
      db.has_added_mass_zero = true;
      db.added_mass_zero = matrix(A, k);
    } else {
      finite.push_back(k);
    }
  }
  if (!dropped.empty()) {
    std::string list;
    for (double w : dropped) list += (list.empty() ? "" : ", ") + show(w);
    db.warnings.push_back("Capytaine file '" + path + "': " + std::to_string(dropped.size()) +
                          " frequencies with NaN coefficients dropped (omega = " + list + " rad/s)");
  }
  std::sort(finite.begin(), finite.end(), [&](std::size_t a, std::size_t b) { return omega_all[a] < omega_all[b]; });
  for (std::size_t k : finite) {
    if (!db.omega.empty() && omega_all[k] == db.omega.back())
      f.fail("omega", "holds the frequency " + show(omega_all[k]) + " twice");
    db.omega.push_back(omega_all[k]);
    db.added_mass.push_back(matrix(A, k));
    db.damping.push_back(matrix(Bv, k));
  }

  if (f.has("wave_direction")) {
    const auto dirs = f.doubles("wave_direction");
    std::vector<std::size_t> order(dirs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dirs[a] < dirs[b]; });
    for (auto k : order) db.heading.push_back(dirs[k]);
    // Which index of the 'complex' dimension is the real part ("re", "im" coordinate).
    std::size_t re = 0, im = 1;
    if (f.has("complex")) {
      const auto parts = f.strings("complex");
      for (std::size_t k = 0; k < parts.size(); ++k) {
        if (text::lower(parts[k]) == "re") re = k;
        if (text::lower(parts[k]) == "im") im = k;
      }
    }
    auto forces = [&](const char* name) {
      std::vector<std::vector<Eigen::VectorXcd>> t;
      if (!f.has(name)) return t;
      const Variable v = readVariable(f, name, {freq_dim, "wave_direction", "influenced_dof", "complex"});
      t.assign(order.size(), std::vector<Eigen::VectorXcd>(finite.size(), Eigen::VectorXcd::Zero(n)));
      for (std::size_t h = 0; h < order.size(); ++h)
        for (std::size_t w = 0; w < finite.size(); ++w)
          for (std::size_t c = 0; c < inf.size(); ++c) {
            std::map<std::string, std::size_t> idx = {
                {freq_dim, finite[w]}, {"wave_direction", order[h]}, {"influenced_dof", c}, {"complex", re}};
            const double x = v.at(idx);
            idx["complex"] = im;
            t[h][w][inf_slot[c]] = Complex(x, v.at(idx));
          }
      return t;
    };
    db.diffraction = forces("diffraction_force");
    db.froude_krylov = forces("Froude_Krylov_force");
    db.excitation = forces("excitation_force");
    if (db.excitation.empty() && !db.diffraction.empty() && !db.froude_krylov.empty()) {
      db.excitation = db.diffraction;
      for (std::size_t h = 0; h < db.excitation.size(); ++h)
        for (std::size_t w = 0; w < db.excitation[h].size(); ++w) db.excitation[h][w] += db.froude_krylov[h][w];
    }
  }
  auto square = [&](const char* name, bool stiffness) {
    if (!f.has(name)) return;
    const Variable v = readVariable(f, name, {"influenced_dof", "radiating_dof"});
    for (std::size_t r = 0; r < rad.size(); ++r)
      for (std::size_t c = 0; c < inf.size(); ++c) {
        const Eigen::Index i = inf_slot[c], j = rad_slot[r];
        if (i / 6 != j / 6) continue;  // no hydrostatic or inertial coupling between bodies
        auto& body = db.bodies[static_cast<std::size_t>(i / 6)];
        (stiffness ? body.hydrostatic_stiffness : body.mass_matrix)(i % 6, j % 6) =
            v.at({{"radiating_dof", r}, {"influenced_dof", c}});
      }
  };
  square("hydrostatic_stiffness", true);
  square("inertia_matrix", false);
  // The rotation centre: the point the moments (and rotations) are about.
  std::vector<double> rc;
  if (f.has("rotation_center")) rc = f.doubles("rotation_center");
  else f.globalVector("rotation_center", rc);
  if (!rc.empty()) {
    if (rc.size() != 3 && rc.size() != 3 * B)
      f.fail("rotation_center", "expected 3 or 3 x " + std::to_string(B) + " values, found " + std::to_string(rc.size()));
    for (std::size_t b = 0; b < B; ++b) {
      const std::size_t o = rc.size() == 3 ? 0 : 3 * b;
      db.bodies[b].reference_point = Vec3(rc[o], rc[o + 1], rc[o + 2]);
      db.bodies[b].cg = db.bodies[b].reference_point;
    }
  }
  std::vector<double> cm;
  if (f.has("center_of_mass")) cm = f.doubles("center_of_mass");
  if (cm.size() == 3 * B)
    for (std::size_t b = 0; b < B; ++b) db.bodies[b].cg = Vec3(cm[3 * b], cm[3 * b + 1], cm[3 * b + 2]);
  db.validate();
  return db;
}

}  // namespace

MultiBodyDatabase readCapytaine(const std::string& path) {
  MultiBodyDatabase db;
  tryInChildProcess(path, "Capytaine NetCDF", [&] { db = readCapytaineFile(NcFile(path), path); });
  return db;
}

HydroDatabase importCapytaine(const std::string& path) { return selectBody(readCapytaine(path)); }

MultiBodyDatabase readCapytaineFromMemory(const std::string& bytes, const std::string& name) {
  return readCapytaineFile(NcFile(name, bytes), name);
}

}  // namespace bhydro
