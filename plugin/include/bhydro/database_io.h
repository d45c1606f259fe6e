// Reading and writing hydrodynamic databases (docs/file-formats.md): bullet-hydro's JSON, WEC-Sim
// BEMIO HDF5, and importers of WAMIT, NEMOH and Capytaine output. Each reader converts to the
// conventions of hydro_database.h (time factor exp(-i w t), SI units, per unit wave amplitude).
// Every reader throws bhydro::Error naming the file and the key, dataset or line at fault.
#pragma once

#include <limits>
#include <string>

#include "bhydro/hydro_database.h"

namespace bhydro {

// ---- Every body of a file (docs/file-formats.md) ----
// What a scene or the command line says where a file cannot (or says otherwise). NaN / unset
// fields keep the file's own value.
struct DatabaseOverrides {
  double density = std::numeric_limits<double>::quiet_NaN();       // kg/m^3: WAMIT dimensionalises with it; others are rescaled
  double length_scale = std::numeric_limits<double>::quiet_NaN();  // m: WAMIT's ULEN (WAMIT files only)
  double depth = std::numeric_limits<double>::quiet_NaN();         // m (inf: deep water); recorded, coefficients unchanged
  bool has_reference_point = false;
  Vec3 reference_point = Vec3::Zero();  // m, world: where a one-body file's coefficients are about
};
// By extension or content, as loadDatabase, but every body: .json, .h5/.hdf5 (BEMIO), .nc
// (Capytaine NetCDF3 or NetCDF4), a WAMIT .out (numeric files beside it) or .1 / base name, a
// NEMOH folder or its Nemoh.cal.
MultiBodyDatabase loadMultiBodyDatabase(const std::string& path, const DatabaseOverrides& overrides = {});
// .json (bhydro bem's format, [N][6B][6B]) or .h5 / .hdf5 (BEMIO, one group per body).
void saveMultiBodyDatabase(const MultiBodyDatabase& db, const std::string& path);

// By extension: .json (bullet-hydro JSON) or .h5 / .hdf5 (BEMIO layout).
void saveDatabase(const HydroDatabase& db, const std::string& path);
// By extension or content: .json, .h5/.hdf5 (BEMIO), .nc (Capytaine NetCDF4), a WAMIT
// .1/.3/.hst set (give the .1 or the base name), a NEMOH results directory (or its parent).
HydroDatabase loadDatabase(const std::string& path);

// ---- bullet-hydro JSON (the `bhydro bem` output; docs/file-formats.md#json) ----
void saveDatabaseJson(const HydroDatabase& db, const std::string& path);
HydroDatabase loadDatabaseJson(const std::string& path);
std::string databaseToJsonString(const HydroDatabase& db);
// `source` names the origin in error messages.
HydroDatabase databaseFromJsonString(const std::string& text, const std::string& source);
// Every body: for B > 1 added_mass/damping are [N][6B][6B], excitation [H][N][6B] and `bodies`
// lists each body's name, reference_point (world), cg, volume, hydrostatic_stiffness, mass_matrix.
// A B = 1 database is written exactly as databaseToJsonString writes it.
std::string multiBodyDatabaseToJsonString(const MultiBodyDatabase& db);
MultiBodyDatabase multiBodyDatabaseFromJsonString(const std::string& text, const std::string& source);
MultiBodyDatabase readDatabaseJson(const std::string& path);

// ---- WEC-Sim BEMIO HDF5 (docs/file-formats.md#bemio-hdf5) ----
// Body 1 of the file; coefficients normalised by rho, rho w, rho g as BEMIO does, and stored
// with WAMIT's exp(+i w t) phase convention (conjugated here on write and read).
void saveDatabaseBemio(const HydroDatabase& db, const std::string& path);
HydroDatabase loadDatabaseBemio(const std::string& path);
// Every body of a BEMIO file (/body1, /body2, ...; the coupled [6B] columns of each body's
// radiation matrices when the file has them).
MultiBodyDatabase readBemio(const std::string& path);
void saveMultiBodyBemio(const MultiBodyDatabase& db, const std::string& path);

// ---- WAMIT (docs/file-formats.md#wamit) ----
struct WamitOptions {
  double ulen = 1.0;                 // WAMIT's ULEN (m): the length scale of the outputs
  double density = kDefaultDensity;  // rho used to dimensionalise, kg/m^3
  double gravity = kDefaultGravity;  // g, m/s^2
  double depth = kInfiniteDepth;     // m: WAMIT's output files do not hold it
  // What the first column (PER) of the numeric files holds (WAMIT's IPEROUT, which follows
  // IPERIN unless set): 1 = period T (s, WAMIT's default), 2 = radian frequency w (rad/s),
  // 3 = infinite-depth nondimensional wavenumber K L = w^2 L / g, 4 = finite-depth nondimensional
  // wavenumber k L (needs depth). The limit rows of the .1 file are recognised by having no
  // damping column: PER = -1 is the zero-frequency (infinite-period) limit, PER = 0 the
  // infinite-frequency (zero-period) one (WAMIT manual, "Zero and infinite wave periods"); we
  // assume these flags whatever iper.
  int iper = 1;
  // Reference point of the outputs (WAMIT's XBODY origin / the point the .gdf is about), m.
  Vec3 reference_point = Vec3::Zero();
};
// `base`: the path without extension (or the .1 file). Reads base.1 (required), base.3
// (diffraction excitation; base.2, Haskind, if there is no .3), base.3fk, base.3sc, base.4
// (RAOs), base.8 / base.9 (mean drift, momentum / pressure integration) and base.hst (each if
// present).
HydroDatabase importWamit(const std::string& base, const WamitOptions& options = {});
// Every body, with the run's parameters from the .out when `path` is (or has beside it) a WAMIT
// .out: rho, g, ULEN, depth, XBODY per body, hydrostatics, mass properties. Options given
// explicitly in `overrides` win over the .out.
MultiBodyDatabase readWamit(const std::string& path, const DatabaseOverrides& overrides = {});

// ---- NEMOH v2/v3 (docs/file-formats.md#nemoh) ----
// `dir`: a NEMOH working folder (holding Nemoh.cal and Results/) or its Results folder.
// rho, g and depth come from Nemoh.cal when it is found, else from these defaults.
struct NemohOptions {
  double density = kDefaultDensity;
  double gravity = kDefaultGravity;
  double depth = kInfiniteDepth;
  // Phase unit of the force files: NEMOH v2 writes radians, v3 degrees. kAuto: degrees when the
  // header says "deg" or some |phase| exceeds pi, radians otherwise.
  enum class PhaseUnit { kAuto, kRadians, kDegrees } phase_unit = PhaseUnit::kAuto;
  Vec3 reference_point = Vec3::Zero();  // the point moments are about (Nemoh.cal rotation axes)
};
HydroDatabase importNemoh(const std::string& dir, const NemohOptions& options = {});
// Every body of a NEMOH case (`path`: the folder, its Results folder or its Nemoh.cal).
MultiBodyDatabase readNemoh(const std::string& path, const NemohOptions& options = {});

// ---- Capytaine NetCDF4 (docs/file-formats.md#capytaine) ----
// The dataset written by capytaine.io.xarray.separate_complex_values + to_netcdf: variables
// omega, wave_direction, radiating_dof, influenced_dof, added_mass, radiation_damping,
// diffraction_force, Froude_Krylov_force (complex split along a 'complex' dimension).
HydroDatabase importCapytaine(const std::string& path);
// Every body of a Capytaine dataset, NetCDF3 classic or NetCDF4 (read through netCDF-C); NaN
// frequencies dropped with a warning (MultiBodyDatabase::warnings) naming them.
MultiBodyDatabase readCapytaine(const std::string& path);

}  // namespace bhydro
