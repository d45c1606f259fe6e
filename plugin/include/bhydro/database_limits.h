// Limits on what a hydrodynamic database file may declare, checked by every reader before it
// sizes anything from the file (docs/file-formats.md, "Limits"). They sit beside limits.h
// rather than in it because limits.h is included by mesh.h and scene.h, and a change there
// recompiles most of the project; the namespace is the same.
#pragma once

#include <cstddef>

namespace bhydro::limits {

// Bodies (structures) of one database: NEMOH's "body <n>" zone titles, AQWA's "S T R U C T U R
// E <n>" banners, WAMIT's mode indices (6 rigid-body modes a body). The matrices of a database
// are 6B x 6B per frequency, so the body count is what a corrupt file can make huge (a fuzzed
// AQWA structure 1910 asked for 2.3 GB); 100 bodies is far above any farm or fleet solved as
// one coupled problem.
constexpr int kMaxDatabaseBodies = 100;
// Rigid-body modes of one database: 6 a body.
constexpr int kMaxDatabaseModes = 6 * kMaxDatabaseBodies;
// Values of one array of a database file (a NetCDF variable, an HDF5 dataset), checked against
// the product of its declared dimensions before it is read: 10^8 doubles are 800 MB, far above
// the largest real table (1000 frequencies x 60 x 60 added masses of ten bodies are 3.6 x 10^6)
// and below what a fuzzed header can ask (a NetCDF4 variable of 12.9 x 10^9 values, 103 GB).
constexpr std::size_t kMaxDatabaseValues = 100000000;

}  // namespace bhydro::limits
