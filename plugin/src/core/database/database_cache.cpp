// Database cache: FNV-1a 128 keys and a directory of JSON entries. See database_cache.h.
#include "bhydro/database_cache.h"

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "bhydro/database_io.h"
#include "bhydro/error.h"

namespace bhydro {
namespace {

namespace fs = std::filesystem;

// FNV-1a 128: offset basis 0x6c62272e07bb014262b821756295c58d, prime 2^88 + 2^8 + 0x3b.
constexpr unsigned __int128 kOffset =
    (static_cast<unsigned __int128>(0x6c62272e07bb0142ULL) << 64) | 0x62b821756295c58dULL;
constexpr unsigned __int128 kPrime = (static_cast<unsigned __int128>(1) << 88) + (1u << 8) + 0x3b;

void littleEndian(std::uint64_t v, unsigned char out[8]) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}

std::string toHex(unsigned __int128 h) {
  static const char* digits = "0123456789abcdef";
  std::string s(32, '0');
  for (int i = 31; i >= 0; --i) {
    s[i] = digits[static_cast<unsigned>(h & 0xF)];
    h >>= 4;
  }
  return s;
}

}  // namespace

std::string fnv1a128Hex(const std::string& bytes) {
  unsigned __int128 h = kOffset;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kPrime;
  }
  return toHex(h);
}

CacheKey::CacheKey() : h_(kOffset) { add("format", std::string("bullet-hydro database cache v1")); }

void CacheKey::bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h_ ^= p[i];
    h_ *= kPrime;
  }
}

void CacheKey::tag(const std::string& name, char type) {
  unsigned char len[8];
  littleEndian(name.size(), len);
  bytes(len, 8);
  bytes(name.data(), name.size());
  bytes(&type, 1);
}

CacheKey& CacheKey::add(const std::string& name, const std::string& value) {
  tag(name, 's');
  unsigned char len[8];
  littleEndian(value.size(), len);
  bytes(len, 8);
  bytes(value.data(), value.size());
  return *this;
}

CacheKey& CacheKey::add(const std::string& name, double value) {
  tag(name, 'd');
  if (value == 0.0) value = 0.0;  // -0 -> +0
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  unsigned char b[8];
  littleEndian(bits, b);
  bytes(b, 8);
  return *this;
}

CacheKey& CacheKey::add(const std::string& name, std::int64_t value) {
  tag(name, 'i');
  unsigned char b[8];
  littleEndian(static_cast<std::uint64_t>(value), b);
  bytes(b, 8);
  return *this;
}

CacheKey& CacheKey::add(const std::string& name, const Vec3& v) {
  for (int i = 0; i < 3; ++i) add(name + "[" + std::to_string(i) + "]", v[i]);
  return *this;
}

CacheKey& CacheKey::add(const std::string& name, const Mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) add(name + "[" + std::to_string(i) + "][" + std::to_string(j) + "]", m(i, j));
  return *this;
}

CacheKey& CacheKey::addMesh(const std::string& name, const TriangleMesh& mesh) {
  add(name + ".vertex_count", static_cast<std::int64_t>(mesh.vertices.size()));
  for (const auto& v : mesh.vertices)
    for (int i = 0; i < 3; ++i) {
      double x = v[i] == 0.0 ? 0.0 : v[i];
      std::uint64_t bits;
      std::memcpy(&bits, &x, 8);
      unsigned char b[8];
      littleEndian(bits, b);
      bytes(b, 8);
    }
  add(name + ".triangle_count", static_cast<std::int64_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      unsigned char b[8];
      littleEndian(static_cast<std::uint64_t>(static_cast<std::int64_t>(t[i])), b);
      bytes(b, 8);
    }
  return *this;
}

std::string CacheKey::hex() const { return toHex(h_); }

std::string databaseCacheKey(const CacheInputs& in) {
  if (!in.mesh) throw Error("databaseCacheKey: no mesh");
  CacheKey k;
  k.addMesh("mesh", *in.mesh);
  k.add("mass", in.mass).add("cg", in.cg).add("inertia", in.inertia);
  for (const auto& [n, v] : in.settings) k.add("setting:" + n, v);
  for (const auto& [n, v] : in.numbers) k.add("number:" + n, v);
  return k.hex();
}

std::string defaultCacheDirectory() {
  auto env = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : std::string();
  };
  if (const std::string d = env("BHYDRO_CACHE_DIR"); !d.empty()) return d;
  if (const std::string x = env("XDG_CACHE_HOME"); !x.empty()) return (fs::path(x) / "bullet-hydro").string();
  if (const std::string h = env("HOME"); !h.empty()) return (fs::path(h) / ".cache" / "bullet-hydro").string();
  throw Error("no cache directory: set BHYDRO_CACHE_DIR, XDG_CACHE_HOME or HOME");
}

namespace {
void checkKey(const std::string& key) {
  if (key.empty() || key.size() > 128) throw Error("database cache: invalid key '" + key + "'");
  for (char c : key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      throw Error("database cache: invalid key '" + key + "' (letters, digits, - and _ only)");
}
}  // namespace

DatabaseCache::DatabaseCache(std::string directory) : directory_(std::move(directory)) {
  if (directory_.empty()) throw Error("database cache: empty directory");
}

std::string DatabaseCache::pathFor(const std::string& key) const {
  checkKey(key);
  return (fs::path(directory_) / (key + ".json")).string();
}

bool DatabaseCache::contains(const std::string& key) const { return fs::is_regular_file(pathFor(key)); }

std::optional<HydroDatabase> DatabaseCache::load(const std::string& key) const {
  const std::string p = pathFor(key);
  if (!fs::is_regular_file(p)) return std::nullopt;
  return loadDatabaseJson(p);
}

void DatabaseCache::store(const std::string& key, const HydroDatabase& db) const {
  const std::string p = pathFor(key);
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw Error("database cache: cannot create '" + directory_ + "': " + ec.message());
  const std::string tmp = p + ".tmp." + std::to_string(::getpid());
  saveDatabaseJson(db, tmp);
  fs::rename(tmp, p, ec);
  if (ec) {
    fs::remove(tmp);
    throw Error("database cache: cannot store '" + p + "': " + ec.message());
  }
}

bool DatabaseCache::remove(const std::string& key) const {
  fs::remove(velocitiesPathFor(key));
  return fs::remove(pathFor(key));
}

namespace {

// v2: the panel potentials and the waterline edges too (the waterline term of
// QuadraticVelocityModel); v3: the rows of the edge points after the panels' (bem_edge_velocity.h,
// same layout); a v1 or v2 file is stale and solved again.
constexpr char kVelocityMagic[] = "bhydro panel velocities v3\n";
constexpr char kVelocityMagicV1[] = "bhydro panel velocities v1\n";
constexpr char kVelocityMagicV2[] = "bhydro panel velocities v2\n";

// Raw little-endian doubles and 64-bit sizes (the hosts we build on are little-endian; the
// static_assert below refuses a build where the bytes would mean something else).
static_assert(sizeof(double) == 8, "IEEE-754 doubles expected");

class VelocityWriter {
 public:
  explicit VelocityWriter(std::ofstream& out) : out_(out) {}
  void size(std::uint64_t n) {
    unsigned char b[8];
    littleEndian(n, b);
    out_.write(reinterpret_cast<const char*>(b), 8);
  }
  void real(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    size(bits);
  }
  void matrix(const Eigen::MatrixXcd& m) {
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        real(m(r, c).real());
        real(m(r, c).imag());
      }
  }

 private:
  std::ofstream& out_;
};

class VelocityReader {
 public:
  VelocityReader(std::ifstream& in, const std::string& path) : in_(in), path_(path) {}
  std::uint64_t size(std::uint64_t limit = std::uint64_t(1) << 40) {
    unsigned char b[8];
    in_.read(reinterpret_cast<char*>(b), 8);
    if (!in_) throw Error("database cache: '" + path_ + "' is truncated");
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(b[i]) << (8 * i);
    if (v > limit) throw Error("database cache: '" + path_ + "' is damaged (a size of " + std::to_string(v) + ")");
    return v;
  }
  double real() {
    const std::uint64_t bits = size(~std::uint64_t(0));
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  Eigen::MatrixXcd matrix(std::size_t rows, std::size_t cols = 3) {
    Eigen::MatrixXcd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        const double re = real();
        m(r, c) = Complex(re, real());
      }
    return m;
  }

 private:
  std::ifstream& in_;
  const std::string& path_;
};

}  // namespace

std::string DatabaseCache::velocitiesPathFor(const std::string& key) const {
  checkKey(key);
  return (fs::path(directory_) / (key + ".velocities.bin")).string();
}

std::optional<PanelVelocityTable> DatabaseCache::loadPanelVelocities(const std::string& key) const {
  const std::string p = velocitiesPathFor(key);
  if (!fs::is_regular_file(p)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  std::string magic(sizeof(kVelocityMagic) - 1, '\0');
  in.read(magic.data(), std::streamsize(magic.size()));
  // v1 (no potentials) and v2 (no edge points): solved again.
  if (in && (magic == kVelocityMagicV1 || magic == kVelocityMagicV2)) return std::nullopt;
  if (!in || magic != kVelocityMagic) throw Error("database cache: '" + p + "' is not a panel velocity table");
  VelocityReader r(in, p);
  PanelVelocityTable t;
  const std::size_t n = r.size(), nw = r.size(), nh = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 c, nrm;
    for (int k = 0; k < 3; ++k) c[k] = r.real();
    for (int k = 0; k < 3; ++k) nrm[k] = r.real();
    t.centroid.push_back(c);
    t.normal.push_back(nrm);
    t.area.push_back(r.real());
  }
  for (std::size_t w = 0; w < nw; ++w) t.omega.push_back(r.real());
  for (std::size_t h = 0; h < nh; ++h) t.heading.push_back(r.real());
  t.diffraction.resize(nw);
  t.radiation.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    for (std::size_t h = 0; h < nh; ++h) t.diffraction[w].push_back(r.matrix(n));
    for (int j = 0; j < 6; ++j) t.radiation[w].push_back(r.matrix(n));
  }
  t.diffraction_potential.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    for (std::size_t h = 0; h < nh; ++h) t.diffraction_potential[w].push_back(r.matrix(n, 1).col(0));
    t.radiation_potential.push_back(r.matrix(n, 6));
  }
  const std::size_t ne = r.size();
  for (std::size_t e = 0; e < ne; ++e) {
    WaterlineEdge edge;
    edge.panel = r.size(n ? n - 1 : 0);
    for (int k = 0; k < 3; ++k) edge.a[k] = r.real();
    for (int k = 0; k < 3; ++k) edge.b[k] = r.real();
    for (int k = 0; k < 3; ++k) edge.normal[k] = r.real();
    t.waterline.push_back(edge);
  }
  return t;
}

void DatabaseCache::storePanelVelocities(const std::string& key, const PanelVelocityTable& t) const {
  const std::string p = velocitiesPathFor(key);
  const std::size_t n = t.centroid.size(), nw = t.omega.size(), nh = t.heading.size();
  if (t.normal.size() != n || t.area.size() != n || t.diffraction.size() != nw || t.radiation.size() != nw ||
      t.diffraction_potential.size() != nw || t.radiation_potential.size() != nw)
    throw Error("database cache: inconsistent panel velocity table");
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw Error("database cache: cannot create '" + directory_ + "': " + ec.message());
  const std::string tmp = p + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("database cache: cannot write '" + tmp + "'");
    out.write(kVelocityMagic, sizeof(kVelocityMagic) - 1);
    VelocityWriter wr(out);
    wr.size(n);
    wr.size(nw);
    wr.size(nh);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) wr.real(t.centroid[i][k]);
      for (int k = 0; k < 3; ++k) wr.real(t.normal[i][k]);
      wr.real(t.area[i]);
    }
    for (double w : t.omega) wr.real(w);
    for (double h : t.heading) wr.real(h);
    for (std::size_t w = 0; w < nw; ++w) {
      if (t.diffraction[w].size() != nh || t.radiation[w].size() != 6)
        throw Error("database cache: inconsistent panel velocity table");
      for (const auto& m : t.diffraction[w]) wr.matrix(m);
      for (const auto& m : t.radiation[w]) wr.matrix(m);
    }
    for (std::size_t w = 0; w < nw; ++w) {
      if (t.diffraction_potential[w].size() != nh || t.radiation_potential[w].rows() != Eigen::Index(n) ||
          t.radiation_potential[w].cols() != 6)
        throw Error("database cache: inconsistent panel velocity table");
      for (const auto& phi : t.diffraction_potential[w]) {
        if (phi.size() != Eigen::Index(n)) throw Error("database cache: inconsistent panel velocity table");
        wr.matrix(phi);
      }
      wr.matrix(t.radiation_potential[w]);
    }
    wr.size(t.waterline.size());
    for (const WaterlineEdge& e : t.waterline) {
      wr.size(e.panel);
      for (int k = 0; k < 3; ++k) wr.real(e.a[k]);
      for (int k = 0; k < 3; ++k) wr.real(e.b[k]);
      for (int k = 0; k < 3; ++k) wr.real(e.normal[k]);
    }
    if (!out) throw Error("database cache: cannot write '" + tmp + "'");
  }
  fs::rename(tmp, p, ec);
  if (ec) {
    fs::remove(tmp);
    throw Error("database cache: cannot store '" + p + "': " + ec.message());
  }
}

}  // namespace bhydro
