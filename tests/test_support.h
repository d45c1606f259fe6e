// Shared helpers for the tests: paths to the source tree and the CLI, running a command.
#pragma once

#include <functional>
#include <string>

namespace bhydro::test {

// Absolute path of a file in the source tree, e.g. sourcePath("meshes/seed_cylinder_1.obj").
std::string sourcePath(const std::string& relative);
// Path of the built bhydro program.
std::string cliPath();
// A fresh, empty directory under the build tree for one test's files: scratch/SUITE.TEST/NAME
// (inside a running test), so tests run in parallel never share one.
std::string scratchDir(const std::string& name);
// Writes text to a file (creating directories) and returns the path.
std::string writeFile(const std::string& path, const std::string& text);
// The bytes of a file ("" when it cannot be read).
std::string readFile(const std::string& path);

struct CommandResult {
  int exit_code = 0;
  std::string output;  // stdout and stderr together
};
// Runs `bhydro ARGS` through the shell, capturing its output.
CommandResult runCli(const std::string& args);

// The message of the bhydro::Error that f throws ("" when it throws none).
std::string errorOf(const std::function<void()>& f);
inline bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace bhydro::test

// A command that must fail clearly: non-zero exit, `text` in its output, no crash.
#define EXPECT_FAILS_WITH(result, text)                                                  \
  do {                                                                                   \
    const auto r_ = (result);                                                            \
    EXPECT_NE(r_.exit_code, 0) << r_.output;                                             \
    EXPECT_TRUE(::bhydro::test::contains(r_.output, text)) << "output: " << r_.output;   \
    EXPECT_FALSE(::bhydro::test::contains(r_.output, "Segmentation")) << r_.output;      \
  } while (0)
