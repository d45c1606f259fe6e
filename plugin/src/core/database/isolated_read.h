// A reader of untrusted files tried first in a child process (fork), so that a crash or a leak
// inside a third-party parser (HDF5, netCDF-C) on a malformed file becomes a bhydro::Error
// naming the file instead of a dead process (issue 15; docs/development.md, "Fuzzing").
// Internal to bhydro_core (POSIX only).
#pragma once

#include <functional>
#include <string>

namespace bhydro {

// Runs `read` in a forked child first. If the child ends with a bhydro::Error, that error is
// thrown here with the same message (the file is never parsed in this process); if the child
// dies of a signal or exits otherwise, an Error naming `path`, `format` and the signal is
// thrown. Only when the child read the file without error does `read` run in this process,
// where it cannot do worse than it did in the child (the same bytes, the same code).
// Why: HDF5 1.10.8 and netCDF-C 4.9.0 (Debian 12) read out of bounds (SEGV in H5HG_read, under
// nc_open) or leak their metadata cache (H5O_protect) on some malformed files, found by
// fuzz/fuzz_database_capytaine and fuzz/fuzz_database_bemio; no check of ours before the call
// can tell those files apart.
// A child still reading after `time_limit_seconds` is killed and that is an Error too: these
// files are read in well under a second, and a parser looping or allocating without bound on a
// malformed header (a NetCDF3 header that made netCDF-C 4.9.0 ask for 13 GB, found by
// fuzz/fuzz_database_capytaine) must not hang the caller.
void tryInChildProcess(const std::string& path, const std::string& format, const std::function<void()>& read,
                       int time_limit_seconds = 60);

}  // namespace bhydro
