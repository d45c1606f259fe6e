// Small RAII layer over the HDF5 C API for the BEMIO and Capytaine (NetCDF4) files.
// Internal to bhydro_core. Every failure throws bhydro::Error naming the file and dataset.
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace bhydro::h5 {

class File {
 public:
  enum class Mode { kCreate, kRead, kAppend };  // kAppend: an existing file, read and written
  File(const std::string& path, Mode mode);
  // Reads an HDF5 file image (the bytes of a file) held in memory, through HDF5's core driver
  // (H5Pset_fapl_core, H5Pset_file_image), in place: `image` must outlive the File. `name`
  // stands for the path in errors.
  File(const std::string& name, const std::string& image);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id() const { return id_; }
  const std::string& path() const { return path_; }

  bool exists(const std::string& object_path) const;  // a group or dataset, every component
  bool isString(const std::string& dataset) const;
  bool hasAttribute(const std::string& object_path, const std::string& name) const;

  // Writing: intermediate groups are created as needed.
  void writeDoubles(const std::string& dataset, const std::vector<hsize_t>& dims, const double* data,
                    const std::string& description = "", const std::string& units = "");
  void writeString(const std::string& dataset, const std::string& value);
  // A one-dimensional array of variable-length strings.
  void writeStrings(const std::string& dataset, const std::vector<std::string>& values);

  // Reading: any numeric type converts to double. `dims` receives the dataspace dimensions
  // (empty for a scalar).
  std::vector<double> readDoubles(const std::string& dataset, std::vector<hsize_t>* dims = nullptr) const;
  // Like readDoubles but requires exactly `count` values.
  std::vector<double> readDoubles(const std::string& dataset, std::size_t count) const;
  double readScalar(const std::string& dataset) const;
  std::string readString(const std::string& dataset) const;
  std::vector<std::string> readStrings(const std::string& dataset) const;
  double readDoubleAttribute(const std::string& object_path, const std::string& name) const;
  std::string readStringAttribute(const std::string& object_path, const std::string& name) const;

  // NetCDF4 / HDF5 dimension scales: the names of the datasets attached to each dimension (from
  // the DIMENSION_LIST attribute), e.g. {"/omega", "/radiating_dof", "/influenced_dof"}.
  // Empty when the dataset has no DIMENSION_LIST.
  std::vector<std::string> dimensionNames(const std::string& dataset) const;

  [[noreturn]] void fail(const std::string& dataset, const std::string& what) const;

  // The caller's bytes of a file image, which the library reads in place (h5_util.cpp).
  struct ImageInPlace {
    const char* data = nullptr;
    std::size_t size = 0;
  };

 private:
  std::string path_;
  hid_t id_ = -1;
  ImageInPlace image_;
};

// Lets HDF5 keep the freed structures of one open file for the next (its free-list limits,
// once a process): for readers of many files, such as the file-image readers under the fuzzer
// (netCDF-C's NetCDF4 files go through HDF5 too). Memory held: at most 8 MB more.
void keepFreedMetadataForReuse();

// True when the file starts with the HDF5 signature (NetCDF4 files are HDF5 files).
bool isHdf5File(const std::string& path);

}  // namespace bhydro::h5
