// bhydro bem over MPI ranks: the frequencies dealt round-robin to the ranks (frequency k to rank
// k mod N), each rank solving its own with the panel solver, rank 0 (which also computes the
// limits A(0), A(inf)) gathering them into the one database. Every frequency is solved
// independently of the others (solveHydroDatabase), so the database is the same, bit for bit,
// as the single-process one.
#pragma once

#include "bhydro/bem_solver.h"
#include "bhydro/hydro_database.h"

namespace bhydro::cli {

#ifdef BHYDRO_HAVE_MPI
// Collective over MPI_COMM_WORLD (initialises and finalises MPI); the database is complete on
// rank 0 only (`*is_root`). More ranks than frequencies is an Error.
HydroDatabase solveHydroDatabaseOverRanks(const TriangleMesh& hull, const bem::BemOptions& options, bool* is_root);
#endif

}  // namespace bhydro::cli
