#include "harness_support.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/memory_readers.h"

namespace bhydro::fuzz {

// In memory where the machine has it: /dev/shm (tmpfs) unless TMPDIR names another place. On a
// disk (ext4) every execution's seven writes cost a block-device flush each: ext4 writes a file's
// data back when a file truncated to zero is closed (auto_da_alloc): 5000 WAMIT executions took
// 8.8 s of CPU and 48 s of wall time on /tmp, 3.3 s and 5.5 s on /dev/shm with a new file each
// time (perf and the figures: docs/development.md, "Measured, fifth session").
namespace {
std::filesystem::path scratchParent() {
  std::error_code ec;
  if (std::getenv("TMPDIR") == nullptr && std::filesystem::is_directory("/dev/shm", ec)) return "/dev/shm";
  return std::filesystem::temp_directory_path();
}

// The folder, removed with what it holds when the process ends normally (libFuzzer's exit after
// -runs or -max_total_time runs static destructors), so that runs do not fill /dev/shm.
struct ScratchFolder {
  std::string path;
  ScratchFolder() {
    const std::filesystem::path p = scratchParent() / ("bhydro-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    path = p.string();
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

std::string scratchDir() {
  static const ScratchFolder folder;
  return folder.path;
}

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(scratchDir()) / name;
  std::filesystem::create_directories(path.parent_path());
  // A new file, not the old one truncated (the ext4 flush above).
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

std::vector<std::string> splitAtNul(const std::uint8_t* data, std::size_t size, std::size_t max_parts) {
  std::vector<std::string> parts(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && parts.size() < max_parts) {
      parts.emplace_back();
    } else {
      parts.back().push_back(static_cast<char>(data[i]));
    }
  }
  return parts;
}

void writeParts(const std::vector<std::string>& parts, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i < parts.size()) {
      writeInput(reinterpret_cast<const std::uint8_t*>(parts[i].data()), parts[i].size(), names[i]);
    } else {
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path(scratchDir()) / names[i], ec);
    }
  }
}

void expectCleanError(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error&) {
  }
}

void fuzzMeshFile(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  expectCleanError([&] { loadMeshFromMemory(bytes, extension, "fuzz_input" + extension); });
}

}  // namespace bhydro::fuzz
