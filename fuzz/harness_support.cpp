#include "harness_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/memory_readers.h"

namespace bhydro::fuzz {

std::string scratchDir() {
  static const std::string dir = [] {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / ("bhydro-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p.string();
  }();
  return dir;
}

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(scratchDir()) / name;
  std::filesystem::create_directories(path.parent_path());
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
