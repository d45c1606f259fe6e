#include "test_support.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "bhydro/error.h"

namespace bhydro::test {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string sourcePath(const std::string& relative) { return std::string(BHYDRO_SOURCE_DIR) + "/" + relative; }

std::string cliPath() { return BHYDRO_CLI_PATH; }

std::string scratchDir(const std::string& name) {
  // Under the running test's own folder: ctest -j runs tests as separate processes in the same
  // working directory, and two tests of one program that share a helper (and so a scratch name)
  // would otherwise remove each other's files (the sixth session's fresh-clone run: the moving-body
  // cylinder tests, started together by their COST, lost a database).
  std::filesystem::path dir = std::filesystem::current_path() / "scratch";
  if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info())
    dir /= std::string(info->test_suite_name()) + "." + info->name();
  dir /= name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string writeFile(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult runCli(const std::string& args) {
  CommandResult result;
  const std::string command = cliPath() + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    result.exit_code = -1;
    return result;
  }
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace bhydro::test
