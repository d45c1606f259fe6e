// bhydro bem over MPI ranks (bem_mpi.h).
#include "bem_mpi.h"

#ifdef BHYDRO_HAVE_MPI
#include "bhydro/error.h"
#include "mpi_session.h"

namespace bhydro::cli {
namespace {

// The per-frequency fields of a database, for MPI, frequency by frequency: A, B (36 each,
// column-major), then per heading Froude-Krylov, diffraction, excitation, [RAO] (6 complex
// each as re, im), [near-field drift], [far-field drift] (6 each).
void packFrequency(const HydroDatabase& db, std::size_t w, std::vector<double>& v) {
  v.insert(v.end(), db.added_mass[w].data(), db.added_mass[w].data() + 36);
  v.insert(v.end(), db.damping[w].data(), db.damping[w].data() + 36);
  auto complex6 = [&](const CVec6& c) {
    for (int i = 0; i < 6; ++i) v.insert(v.end(), {c[i].real(), c[i].imag()});
  };
  for (std::size_t h = 0; h < db.headingCount(); ++h) {
    complex6(db.froude_krylov[h][w]);
    complex6(db.diffraction[h][w]);
    complex6(db.excitation[h][w]);
    if (!db.rao.empty()) complex6(db.rao[h][w]);
    if (!db.drift_near_field.empty()) v.insert(v.end(), db.drift_near_field[h][w].data(), db.drift_near_field[h][w].data() + 6);
    if (!db.drift_far_field.empty()) v.insert(v.end(), db.drift_far_field[h][w].data(), db.drift_far_field[h][w].data() + 6);
    if (!db.drift_middle_field.empty())
      v.insert(v.end(), db.drift_middle_field[h][w].data(), db.drift_middle_field[h][w].data() + 6);
  }
}

// The inverse, into frequency w of `db` (whose per-frequency fields are sized already).
std::size_t unpackFrequency(const std::vector<double>& v, std::size_t at, HydroDatabase& db, std::size_t w) {
  auto take = [&](double* out, std::size_t n) {
    if (at + n > v.size()) throw Error("bem over MPI: a truncated frequency message from a rank");
    std::copy(v.begin() + at, v.begin() + at + n, out);
    at += n;
  };
  auto complex6 = [&](CVec6& c) {
    double re_im[12];
    take(re_im, 12);
    for (int i = 0; i < 6; ++i) c[i] = Complex(re_im[2 * i], re_im[2 * i + 1]);
  };
  take(db.added_mass[w].data(), 36);
  take(db.damping[w].data(), 36);
  for (std::size_t h = 0; h < db.headingCount(); ++h) {
    complex6(db.froude_krylov[h][w]);
    complex6(db.diffraction[h][w]);
    complex6(db.excitation[h][w]);
    if (!db.rao.empty()) complex6(db.rao[h][w]);
    if (!db.drift_near_field.empty()) take(db.drift_near_field[h][w].data(), 6);
    if (!db.drift_far_field.empty()) take(db.drift_far_field[h][w].data(), 6);
    if (!db.drift_middle_field.empty()) take(db.drift_middle_field[h][w].data(), 6);
  }
  return at;
}

}  // namespace

HydroDatabase solveHydroDatabaseOverRanks(const TriangleMesh& hull, const bem::BemOptions& options, bool* is_root) {
  MpiSession mpi;
  *is_root = mpi.rank() == 0;
  const std::size_t nw = options.omega.size(), ranks = static_cast<std::size_t>(mpi.size());
  const std::size_t rank = static_cast<std::size_t>(mpi.rank());
  if (ranks > nw)
    throw Error("bhydro bem: " + std::to_string(ranks) + " MPI ranks for " + std::to_string(nw) +
                " frequencies: start at most one rank a frequency");
  bem::BemOptions mine = options;
  mine.omega.clear();
  for (std::size_t w = rank; w < nw; w += ranks) mine.omega.push_back(options.omega[w]);
  mine.compute_limits = options.compute_limits && rank == 0;  // once, on rank 0
  mine.progress = options.progress && rank == 0;
  HydroDatabase part;
  std::string error;
  try {
    part = bem::solveHydroDatabase(hull, mine);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (mpi.any(!error.empty())) throw Error(error.empty() ? "bhydro bem: stopped by an error on another MPI rank" : error);
  if (rank != 0) {
    std::vector<double> v;
    for (std::size_t j = 0; j < part.frequencyCount(); ++j) packFrequency(part, j, v);
    mpi.send(v, "", 0);
    return part;
  }
  // Rank 0: its own part widened to every frequency, the others' frequencies received in place.
  HydroDatabase db = part;
  db.omega = options.omega;
  db.added_mass.assign(nw, Mat6::Zero());
  db.damping.assign(nw, Mat6::Zero());
  for (auto* field : {&db.froude_krylov, &db.diffraction, &db.excitation, &db.rao})
    for (auto& row : *field) row.assign(nw, CVec6::Zero());
  for (auto* field : {&db.drift_near_field, &db.drift_far_field, &db.drift_middle_field})
    for (auto& row : *field) row.assign(nw, Vec6::Zero());
  std::vector<double> own;
  for (std::size_t j = 0; j < part.frequencyCount(); ++j) packFrequency(part, j, own);
  std::size_t at = 0;
  for (std::size_t w = 0; w < nw; w += ranks) at = unpackFrequency(own, at, db, w);
  for (std::size_t k = 1; k < ranks; ++k) {
    std::vector<double> v;
    std::string unused;
    const std::size_t source = static_cast<std::size_t>(mpi.receiveAny(v, unused));
    std::size_t pos = 0;
    for (std::size_t w = source; w < nw; w += ranks) pos = unpackFrequency(v, pos, db, w);
  }
  db.validate();
  return db;
}

}  // namespace bhydro::cli
#endif
