#include "h5_util.h"

#include <atomic>
#include <cstring>
#include <fstream>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro::h5 {
namespace {

// Silences the HDF5 library's own error printing while a call that may fail is tried.
struct QuietErrors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

// The most values one dataset or attribute may claim before we allocate for it: 10^8 doubles
// (800 MB), far above any real database (a 10-body BEMIO file of 500 frequencies and 100
// headings holds about 4e6 values in its largest dataset). A corrupt dataspace claimed up to
// 6e17 (fuzz/fuzz_database_bemio: std::vector's allocation past the address space).
constexpr hssize_t kMaxDatasetValues = 100000000;

void checkCount(const File& f, const std::string& dataset, hssize_t n) {
  if (n < 0) f.fail(dataset, "has an unreadable dataspace (the file is malformed)");
  if (n > kMaxDatasetValues)
    f.fail(dataset, "claims " + std::to_string(n) + " values, more than the limit of " +
                        std::to_string(kMaxDatasetValues) + " (the file is malformed)");
}

// A numeric type of 1 to 16 bytes an element (HDF5's integers are 1-8, its floats 2-16: long
// double). A corrupt datatype message claimed 1 929 379 848 bytes for one float, and H5Dread
// allocated a conversion buffer of that size for a scalar (fuzz/fuzz_database_bemio, sixth
// session: out-of-memory; tests/fuzz_regression_test.cpp).
constexpr std::size_t kMaxNumericBytes = 16;

void checkNumericType(const File& f, const std::string& where, hid_t type) {
  const H5T_class_t cls = H5Tget_class(type);
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) f.fail(where, "is not numeric");
  const std::size_t bytes = H5Tget_size(type);
  if (bytes == 0 || bytes > kMaxNumericBytes)
    f.fail(where, "has a numeric type of " + std::to_string(bytes) + " bytes an element, not 1.." +
                      std::to_string(kMaxNumericBytes) + " (the file is malformed)");
}

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream s(path);
  std::string part;
  while (std::getline(s, part, '/'))
    if (!part.empty()) out.push_back(part);
  return out;
}

// File image callbacks that read the caller's bytes in place (as H5LTopen_file_image with
// H5LT_FILE_IMAGE_DONT_COPY | H5LT_FILE_IMAGE_DONT_RELEASE does; HDF5's "File Image
// Operations"): without them H5Pset_file_image copies the image into the property list, the
// property list's copy at H5Fopen copies it again and the core driver a third time. The file
// is opened read-only, so the library never writes to or resizes the buffer; `udata` is the
// File's ImageInPlace, and every "allocation" of the image's size is that buffer.
void* imageMalloc(std::size_t size, H5FD_file_image_op_t, void* udata) {
  const auto* image = static_cast<const File::ImageInPlace*>(udata);
  return size == image->size ? const_cast<char*>(image->data) : nullptr;
}
void* imageMemcpy(void* dest, const void* src, std::size_t, H5FD_file_image_op_t, void*) {
  return dest == src ? dest : nullptr;  // every copy is of the buffer onto itself
}
void* imageRealloc(void*, std::size_t, H5FD_file_image_op_t, void*) { return nullptr; }  // read-only
herr_t imageFree(void*, H5FD_file_image_op_t, void*) { return 0; }  // the caller's bytes
void* udataCopy(void* udata) { return udata; }
herr_t udataFree(void*) { return 0; }

}  // namespace

bool isHdf5File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in.gcount() == 8 && std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0;
}

// HDF5 keeps freed internal structures on free lists for the next file, up to a size per list:
// 64 KB a regular list by default (HDF5 1.10.8, H5FL.c). One file's metadata cache structure
// (H5C_t, whose 64 K-entry hash table alone is 512 KB) is larger, so every open allocated and
// zeroed it afresh; under AddressSanitizer, whose quarantine hands out fresh pages, that and
// its page faults nearly doubled an execution of fuzz/fuzz_database_bemio (perf; the sixth
// session's rows of the fuzz table in docs/development.md). Regular lists may now keep 2 MB
// each, 8 MB in all, so a process
// that opens many files reuses one cache structure; the array and block lists (data-sized
// blocks, which a process reading files of many sizes would accumulate) keep HDF5's defaults.
void keepFreedMetadataForReuse() {
  static const bool once = [] {
    H5set_free_list_limits(8 << 20, 2 << 20, 4 << 20, 256 << 10, 16 << 20, 1 << 20);
    return true;
  }();
  (void)once;
}

File::File(const std::string& name, const std::string& image) : path_(name) {
  QuietErrors quiet;
  if (image.size() < 8 || std::memcmp(image.data(), "\x89HDF\r\n\x1a\n", 8) != 0)
    throw Error("'" + name + "' is not an HDF5 file (no HDF5 signature)");
  keepFreedMetadataForReuse();
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  image_ = {image.data(), image.size()};
  H5FD_file_image_callbacks_t callbacks{imageMalloc, imageMemcpy, imageRealloc, imageFree, udataCopy, udataFree, &image_};
  // No backing store: the image is never written back to a file of that name. The callbacks
  // go before the image (HDF5 refuses them after it).
  if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, 64 * 1024, 0) < 0 || H5Pset_file_image_callbacks(fapl.id, &callbacks) < 0 ||
      H5Pset_file_image(fapl.id, const_cast<char*>(image.data()), image.size()) < 0)
    throw Error("cannot open HDF5 file '" + name + "' from memory (file image)");
  // The core driver refuses a name that exists on disk ("file already exists") and takes two
  // opens of one name for the same file: each image gets a name of its own that is no file (as
  // H5LTopen_file_image does).
  static std::atomic<unsigned long> images{0};
  const std::string label = "bhydro-hdf5-file-image-" + std::to_string(++images);
  id_ = H5Fopen(label.c_str(), H5F_ACC_RDONLY, fapl.id);
  if (id_ < 0) throw Error("cannot open HDF5 file '" + name + "'");
}

File::File(const std::string& path, Mode mode) : path_(path) {
  QuietErrors quiet;
  if (mode == Mode::kCreate) {
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0) throw Error("cannot create HDF5 file '" + path + "'");
  } else {
    if (!isHdf5File(path)) throw Error("'" + path + "' is not an HDF5 file (no HDF5 signature)");
    id_ = H5Fopen(path.c_str(), mode == Mode::kAppend ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw Error("cannot open HDF5 file '" + path + "'" + (mode == Mode::kAppend ? " for writing" : ""));
  }
}

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::fail(const std::string& dataset, const std::string& what) const {
  throw Error("HDF5 file '" + path_ + "', dataset '" + dataset + "': " + what);
}

bool File::exists(const std::string& object_path) const {
  QuietErrors quiet;
  std::string prefix;
  for (const auto& c : components(object_path)) {
    prefix += "/" + c;
    // H5Lexists fails (< 0), rather than answering 0, when the group to look in is corrupt: a
    // malformed file, not a missing dataset, and HDF5 1.10.8 leaks its metadata cache entries on
    // that path (fuzz/fuzz_database_bemio, tests/fuzz_regression_test.cpp).
    const htri_t found = H5Lexists(id_, prefix.c_str(), H5P_DEFAULT);
    if (found < 0) throw Error("HDF5 file '" + path_ + "' is malformed: object '" + prefix + "' cannot be looked up");
    if (found == 0) return false;
  }
  return !prefix.empty();
}

bool File::hasAttribute(const std::string& object_path, const std::string& name) const {
  QuietErrors quiet;
  if (object_path != "/" && !exists(object_path)) return false;
  return H5Aexists_by_name(id_, object_path.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

bool File::isString(const std::string& dataset) const {
  if (!exists(dataset)) return false;
  QuietErrors quiet;
  Handle d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (d.id < 0) return false;
  Handle t(H5Dget_type(d.id), H5Tclose);
  return H5Tget_class(t.id) == H5T_STRING;
}

void File::writeDoubles(const std::string& dataset, const std::vector<hsize_t>& dims, const double* data,
                        const std::string& description, const std::string& units) {
  QuietErrors quiet;
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
               H5Sclose);
  Handle d(H5Dcreate2(id_, dataset.c_str(), H5T_IEEE_F64LE, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot create");
  if (H5Dwrite(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail(dataset, "cannot write");
  auto attr = [&](const char* name, const std::string& value) {
    Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(st.id, value.empty() ? 1 : value.size());
    Handle as(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(d.id, name, st.id, as.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.id < 0) fail(dataset, std::string("cannot create attribute ") + name);
    const std::string v = value.empty() ? std::string(1, '\0') : value;
    H5Awrite(a.id, st.id, v.data());
  };
  attr("description", description);
  attr("units", units);
}

void File::writeString(const std::string& dataset, const std::string& value) {
  QuietErrors quiet;
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(st.id, value.empty() ? 1 : value.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle d(H5Dcreate2(id_, dataset.c_str(), st.id, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot create");
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  if (H5Dwrite(d.id, st.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) fail(dataset, "cannot write");
}

void File::writeStrings(const std::string& dataset, const std::vector<std::string>& values) {
  QuietErrors quiet;
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.id, 1);
  Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(st.id, H5T_VARIABLE);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle d(H5Dcreate2(id_, dataset.c_str(), st.id, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot create");
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  if (n > 0 && H5Dwrite(d.id, st.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) fail(dataset, "cannot write");
}

std::vector<double> File::readDoubles(const std::string& dataset, std::vector<hsize_t>* dims) const {
  if (!exists(dataset)) fail(dataset, "missing");
  QuietErrors quiet;
  Handle d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot open (not a dataset?)");
  Handle t(H5Dget_type(d.id), H5Tclose);
  checkNumericType(*this, dataset, t.id);
  Handle space(H5Dget_space(d.id), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> shape(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.id, shape.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  checkCount(*this, dataset, n);
  std::vector<double> out(n > 0 ? static_cast<std::size_t>(n) : 0);
  if (!out.empty() && H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(dataset, "cannot read");
  if (dims) *dims = shape;
  return out;
}

std::vector<double> File::readDoubles(const std::string& dataset, std::size_t count) const {
  std::vector<double> v = readDoubles(dataset);
  if (v.size() != count) {
    std::ostringstream s;
    s << "expected " << count << " values, found " << v.size();
    fail(dataset, s.str());
  }
  return v;
}

double File::readScalar(const std::string& dataset) const { return readDoubles(dataset, 1)[0]; }

std::vector<std::string> File::readStrings(const std::string& dataset) const {
  if (!exists(dataset)) fail(dataset, "missing");
  QuietErrors quiet;
  Handle d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot open");
  Handle t(H5Dget_type(d.id), H5Tclose);
  if (H5Tget_class(t.id) != H5T_STRING) fail(dataset, "is not a string");
  Handle space(H5Dget_space(d.id), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  checkCount(*this, dataset, n);
  std::vector<std::string> out;
  if (H5Tis_variable_str(t.id) > 0) {
    std::vector<char*> ptrs(n, nullptr);
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.id, H5T_VARIABLE);
    if (H5Dread(d.id, mt.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) fail(dataset, "cannot read");
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    H5Dvlen_reclaim(mt.id, space.id, H5P_DEFAULT, ptrs.data());
  } else {
    const std::size_t size = H5Tget_size(t.id);
    checkCount(*this, dataset, hssize_t(size) * n);
    std::vector<char> buf(size * n + 1, '\0');
    if (H5Dread(d.id, t.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) fail(dataset, "cannot read");
    for (hssize_t i = 0; i < n; ++i) {
      std::string s(buf.data() + i * size, size);
      s = s.substr(0, s.find('\0'));
      while (!s.empty() && s.back() == ' ') s.pop_back();  // space-padded (Fortran/MATLAB)
      out.push_back(s);
    }
  }
  return out;
}

std::string File::readString(const std::string& dataset) const {
  auto v = readStrings(dataset);
  if (v.size() != 1) fail(dataset, "expected one string");
  return v[0];
}

double File::readDoubleAttribute(const std::string& object_path, const std::string& name) const {
  QuietErrors quiet;
  Handle a(H5Aopen_by_name(id_, object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.id < 0) fail(object_path, "missing attribute '" + name + "'");
  Handle space(H5Aget_space(a.id), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id) != 1) fail(object_path, "attribute '" + name + "' is not a scalar");
  Handle t(H5Aget_type(a.id), H5Tclose);
  checkNumericType(*this, object_path + "' attribute '" + name, t.id);
  double v = 0;
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) fail(object_path, "cannot read attribute '" + name + "'");
  return v;
}

std::string File::readStringAttribute(const std::string& object_path, const std::string& name) const {
  QuietErrors quiet;
  Handle a(H5Aopen_by_name(id_, object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.id < 0) fail(object_path, "missing attribute '" + name + "'");
  Handle t(H5Aget_type(a.id), H5Tclose);
  if (H5Tget_class(t.id) != H5T_STRING) fail(object_path, "attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(t.id) > 0) {
    char* p = nullptr;
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.id, H5T_VARIABLE);
    if (H5Aread(a.id, mt.id, &p) < 0) fail(object_path, "cannot read attribute '" + name + "'");
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(t.id);
  std::vector<char> buf(size + 1, '\0');
  if (H5Aread(a.id, t.id, buf.data()) < 0) fail(object_path, "cannot read attribute '" + name + "'");
  return std::string(buf.data());
}

std::vector<std::string> File::dimensionNames(const std::string& dataset) const {
  if (!exists(dataset)) fail(dataset, "missing");
  QuietErrors quiet;
  Handle d(H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (d.id < 0) fail(dataset, "cannot open");
  if (H5Aexists(d.id, "DIMENSION_LIST") <= 0) return {};
  Handle a(H5Aopen(d.id, "DIMENSION_LIST", H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a.id), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  checkCount(*this, dataset, n);
  Handle vt(H5Tvlen_create(H5T_STD_REF_OBJ), H5Tclose);
  std::vector<hvl_t> buf(n > 0 ? n : 0);
  if (n <= 0 || H5Aread(a.id, vt.id, buf.data()) < 0) fail(dataset, "cannot read DIMENSION_LIST");
  std::vector<std::string> names;
  for (const auto& v : buf) {
    std::string name;
    if (v.len >= 1) {
      hobj_ref_t ref = static_cast<hobj_ref_t*>(v.p)[0];
      Handle obj(H5Rdereference2(d.id, H5P_DEFAULT, H5R_OBJECT, &ref), H5Oclose);
      if (obj.id >= 0) {
        char tmp[1024] = {};
        H5Iget_name(obj.id, tmp, sizeof(tmp));
        name = tmp;
      }
    }
    names.push_back(name);
  }
  H5Dvlen_reclaim(vt.id, space.id, H5P_DEFAULT, buf.data());
  return names;
}

}  // namespace bhydro::h5
