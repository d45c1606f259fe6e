// NetCDF classic header grammar (netCDF User's Guide, "The NetCDF Classic Format
// Specification"; CDF-5 from "The NetCDF-5 (64-bit data) format"), all integers big endian:
//   header   = magic numrecs dim_list gatt_list var_list
//   magic    = 'C' 'D' 'F' VERSION                     VERSION 1, 2 (64-bit offset) or 5
//   dim_list = ABSENT | NC_DIMENSION nelems [dim ...]  dim  = name dim_length
//   att_list = ABSENT | NC_ATTRIBUTE nelems [attr ...] attr = name nc_type nelems [values ...]
//   var_list = ABSENT | NC_VARIABLE nelems [var ...]   var  = name nelems [dimid ...] vatt_list nc_type vsize begin
//   name     = nelems namestring (padded to 4 bytes)   ABSENT = ZERO ZERO
// nelems, numrecs, dim_length and vsize are 4 bytes (8 in CDF-5), begin 4 bytes (8 in versions
// 2 and 5).
#include "netcdf3_header.h"

#include <string>

#include "bhydro/error.h"

namespace bhydro {
namespace {

class HeaderWalk {
 public:
  HeaderWalk(const unsigned char* bytes, std::size_t size, const std::string& name, int version)
      : bytes_(bytes), size_(size), name_(name), version_(version) {}

  void walk() {
    pos_ = 4;
    count("numrecs");
    list(0x0A, "dimension list", [&](unsigned long long) {
      nameString("dimension name");
      count("dimension length");
    });
    attributes("global attribute list");
    list(0x0B, "variable list", [&](unsigned long long) {
      nameString("variable name");
      const unsigned long long dims = count("variable dimension count");
      need(dims, 4, "variable dimension ids");
      skip(dims * 4);
      attributes("variable attribute list");
      word32("variable type");
      count("variable size");
      skip(version_ == 1 ? 4 : 8);  // begin
    });
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("Capytaine NetCDF file '" + name_ + "' is malformed: its NetCDF3 header " + what);
  }
  void need(unsigned long long items, unsigned long long bytes_each, const char* what) const {
    const unsigned long long left = size_ - pos_;
    if (bytes_each > 0 && items > left / bytes_each)
      fail("claims " + std::to_string(items) + " " + what + " at byte " + std::to_string(pos_) + ", more than the " +
           std::to_string(left) + " bytes left in the file");
  }
  void skip(unsigned long long n) {
    if (n > size_ - pos_) fail("ends at byte " + std::to_string(size_) + ", inside its header");
    pos_ += static_cast<std::size_t>(n);
  }
  unsigned long long word(int bytes) {
    skip(static_cast<unsigned long long>(bytes));
    unsigned long long v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | bytes_[pos_ - bytes + i];
    return v;
  }
  unsigned long long word32(const char*) { return word(4); }
  unsigned long long count(const char*) { return word(version_ == 5 ? 8 : 4); }
  void nameString(const char* what) {
    const unsigned long long n = count(what);
    need(n, 1, what);
    skip((n + 3) / 4 * 4);
  }
  template <typename Item>
  void list(unsigned long long tag, const char* what, Item item) {
    const unsigned long long t = word32(what);
    const unsigned long long n = count(what);
    if (t == 0 && n == 0) return;  // ABSENT
    if (t != tag) fail("has tag " + std::to_string(t) + " where its " + what + " begins");
    // Every entry takes at least 4 bytes (its name's length).
    need(n, 4, (std::string("entries in its ") + what).c_str());
    for (unsigned long long i = 0; i < n; ++i) item(i);
  }
  void attributes(const char* what) {
    list(0x0C, what, [&](unsigned long long) {
      nameString("attribute name");
      const unsigned long long type = word32("attribute type");
      const unsigned long long n = count("attribute value count");
      // Sizes of NC_BYTE, NC_CHAR, NC_SHORT, NC_INT, NC_FLOAT, NC_DOUBLE, and CDF-5's NC_UBYTE,
      // NC_USHORT, NC_UINT, NC_INT64, NC_UINT64.
      static const int kSize[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
      if (type < 1 || type > (version_ == 5 ? 11u : 6u)) fail("has an attribute of unknown type " + std::to_string(type));
      need(n, kSize[type], "attribute values");
      skip((n * kSize[type] + 3) / 4 * 4);
    });
  }

  const unsigned char* bytes_;
  std::size_t size_;
  const std::string& name_;
  int version_;
  std::size_t pos_ = 0;
};

}  // namespace

void checkNetcdf3Header(const unsigned char* bytes, std::size_t size, const std::string& name) {
  if (size < 4 || bytes[0] != 'C' || bytes[1] != 'D' || bytes[2] != 'F') return;
  const int version = bytes[3];
  if (version != 1 && version != 2 && version != 5) return;  // netCDF-C refuses it itself
  HeaderWalk(bytes, size, name, version).walk();
}

}  // namespace bhydro
