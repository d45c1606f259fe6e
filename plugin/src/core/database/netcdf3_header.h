// A check of a NetCDF3 (classic, 64-bit offset, CDF-5) header against the size of its file,
// before netCDF-C reads it (internal to bhydro_core; capytaine_import.cpp).
// Why: netCDF-C 4.9.0 allocates what the header's counts claim before it has the bytes: a var
// whose dimension count is 1.77 billion made NC3_open ask for 7 GB (new_x_NC_var under nc_get_NC,
// found by fuzz/fuzz_database_capytaine; the second session saw 13 GB). Every count here must
// fit in the bytes that are left.
#pragma once

#include <cstddef>
#include <string>

namespace bhydro {

// Walks the header (magic, numrecs, dim_list, gatt_list, var_list; the NetCDF classic format
// specification, "The NetCDF Classic Format Specification", Unidata, netCDF User's Guide,
// Appendix "File Format Specifications") and throws bhydro::Error naming `name`, the list and the
// count that claims more than the `size` bytes of the file hold. Does nothing for bytes that are
// not a NetCDF3 file (no "CDF" magic: NetCDF4 is HDF5).
void checkNetcdf3Header(const unsigned char* bytes, std::size_t size, const std::string& name);

}  // namespace bhydro
