// saveDatabase / loadDatabase: dispatch by extension or content (docs/file-formats.md).
#include "bhydro/database_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "bhydro/error.h"
#include "h5_util.h"

namespace bhydro {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace

void saveDatabase(const HydroDatabase& db, const std::string& path) {
  const std::string e = lowerExtension(path);
  if (e == ".json") return saveDatabaseJson(db, path);
  if (e == ".h5" || e == ".hdf5") return saveDatabaseBemio(db, path);
  throw Error("cannot save hydrodynamic database '" + path + "': unknown extension '" + e +
              "' (use .json or .h5)");
}

HydroDatabase loadDatabase(const std::string& path) {
  const std::string e = lowerExtension(path);
  if (e == ".json") return loadDatabaseJson(path);
  if ((e == ".h5" || e == ".hdf5" || e == ".nc") && fs::is_regular_file(path) && h5::isHdf5File(path)) {
    // BEMIO files have /simulation_parameters; other HDF5 files are taken as NetCDF4 (Capytaine).
    bool bemio = false;
    {
      h5::File f(path, h5::File::Mode::kRead);
      bemio = f.exists("/simulation_parameters");
    }
    return bemio ? loadDatabaseBemio(path) : importCapytaine(path);
  }
  if (e == ".h5" || e == ".hdf5") return loadDatabaseBemio(path);  // reports what is wrong
  if (e == ".nc") return importCapytaine(path);
  for (const char* w : {".1", ".2", ".3", ".3fk", ".3sc", ".4", ".hst"})
    if (e == w) return importWamit(path);
  if (fs::is_directory(path)) return importNemoh(path);
  if (fs::is_regular_file(path) && h5::isHdf5File(path)) {
    // BEMIO files have /simulation_parameters; anything else HDF5 is taken as NetCDF4.
    bool bemio = false;
    {
      h5::File f(path, h5::File::Mode::kRead);
      bemio = f.exists("/simulation_parameters");
    }
    return bemio ? loadDatabaseBemio(path) : importCapytaine(path);
  }
  if (fs::is_regular_file(path + ".1")) return importWamit(path);
  if (!fs::exists(path)) throw Error("hydrodynamic database '" + path + "' not found");
  throw Error("hydrodynamic database '" + path +
              "': unknown format (expected .json, .h5, .nc, a WAMIT .1 or base name, or a NEMOH folder)");
}

}  // namespace bhydro

// Temporary: the single-body readers wrapped (replaced reader by reader on branch db-import).
namespace bhydro {
MultiBodyDatabase loadMultiBodyDatabase(const std::string& path, const DatabaseOverrides&) {
  return MultiBodyDatabase::fromSingle(loadDatabase(path));
}
void saveMultiBodyDatabase(const MultiBodyDatabase& db, const std::string& path) {
  saveDatabase(selectBody(db), path);
}
std::string multiBodyDatabaseToJsonString(const MultiBodyDatabase& db) { return databaseToJsonString(selectBody(db)); }
MultiBodyDatabase multiBodyDatabaseFromJsonString(const std::string& text, const std::string& source) {
  return MultiBodyDatabase::fromSingle(databaseFromJsonString(text, source));
}
MultiBodyDatabase readDatabaseJson(const std::string& path) { return MultiBodyDatabase::fromSingle(loadDatabaseJson(path)); }
MultiBodyDatabase readBemio(const std::string& path) { return MultiBodyDatabase::fromSingle(loadDatabaseBemio(path)); }
MultiBodyDatabase readWamit(const std::string& path, const DatabaseOverrides&) {
  return MultiBodyDatabase::fromSingle(importWamit(path));
}
MultiBodyDatabase readNemoh(const std::string& path, const NemohOptions& o) {
  return MultiBodyDatabase::fromSingle(importNemoh(path, o));
}
MultiBodyDatabase readCapytaine(const std::string& path) { return MultiBodyDatabase::fromSingle(importCapytaine(path)); }
void saveMultiBodyBemio(const MultiBodyDatabase& db, const std::string& path) { saveDatabaseBemio(selectBody(db), path); }
}  // namespace bhydro
