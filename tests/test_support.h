// Shared helpers for the tests: paths to the source tree and the CLI, running a command.
#pragma once

#include <string>

namespace bhydro::test {

// Absolute path of a file in the source tree, e.g. sourcePath("meshes/seed_cylinder_1.obj").
std::string sourcePath(const std::string& relative);
// Path of the built bhydro program.
std::string cliPath();
// A fresh, empty directory under the build tree for one test's files.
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

}  // namespace bhydro::test
