#include "thread_clock.h"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bhydro::render {

double liveThreadsCpuSeconds(const char* prefix) {
  std::error_code ec;
  std::filesystem::directory_iterator tasks("/proc/self/task", ec);
  if (ec) return 0.0;
  const double tick = double(sysconf(_SC_CLK_TCK));
  double sum = 0.0;
  for (const auto& task : tasks) {
    std::ifstream in(task.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;  // the thread ended meanwhile
    // "tid (name) state ppid ...": the name may hold spaces and parentheses, so split at the last ')'.
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    const std::string name = line.substr(open + 1, close - open - 1);
    if (std::strncmp(name.c_str(), prefix, std::strlen(prefix)) != 0) continue;
    // After the name: state (field 3) ... utime (14) and stime (15), proc(5).
    std::istringstream fields(line.substr(close + 2));
    std::string skip;
    for (int field = 3; field < 14; ++field) fields >> skip;
    double utime = 0.0, stime = 0.0;
    if (fields >> utime >> stime) sum += (utime + stime) / tick;
  }
  return sum;
}

}  // namespace bhydro::render
