// bhydro run SCENE.json --out FILE.csv: runs a scene and prints a summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "cli_util.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string scene;
  std::string out;
  std::string duration;  // empty: the scene's
  std::string threads;   // threads for the force models; empty: the scene's
};

// --threads N: an integer in [0, 1024] (0: one per hardware thread), as the scene key.
int parseThreads(const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > 1024)
    throw Error("--threads: '" + text + "' is not an integer in [0, 1024] (0: one per hardware thread)");
  return static_cast<int>(v);
}

// --duration S: a number (inf, nan, negatives and absurd lengths are refused by checkRunLength).
double parseDuration(const std::string& text) {
  const std::optional<double> v = parseNumber(text);
  if (!v) throw Error("--duration: '" + text + "' is not a number of seconds");
  return *v;
}

struct BodySummary {
  Vec3 min = Vec3::Constant(1e300), max = Vec3::Constant(-1e300);
  Vec3 rpy_min = Vec3::Constant(1e300), rpy_max = Vec3::Constant(-1e300);
};

int run(const Options& o) {
  SceneDef scene = loadScene(o.scene);
  if (!o.duration.empty()) {
    // The override goes through the scene's own checks: the step limit and the output interval.
    const double d = parseDuration(o.duration);
    checkRunLength(scene, d, "--duration");
    scene.duration = d;
  }
  if (!o.threads.empty()) scene.threads = parseThreads(o.threads);
  Simulation sim(scene);
  std::ofstream csv;
  if (!o.out.empty()) {
    csv.open(o.out);
    if (!csv) throw Error("cannot write '" + o.out + "'");
  }
  CsvRecorder recorder(sim.hydro());
  if (csv.is_open()) recorder.writeHeader(csv);
  const long steps = std::lround(scene.duration / scene.dt);
  const long every = scene.output_interval > 0.0 ? std::max(1L, std::lround(scene.output_interval / scene.dt)) : 1L;
  std::vector<BodySummary> summary(sim.hydro().bodies().size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();  // CPU time of the process, all threads
  for (long i = 0; i < steps; ++i) {
    try {
      sim.step();
    } catch (const Error&) {
      // The rows written so far are kept: they show how the run went wrong.
      if (csv.is_open()) {
        csv.flush();
        std::cerr << "bhydro: the time series written so far is kept in " << o.out << "\n";
      }
      throw;
    }
    for (std::size_t b = 0; b < summary.size(); ++b) {
      const auto& body = *sim.hydro().bodies()[b];
      const Vec3 p = body.state().pose.position;
      const Vec3 rpy = rollPitchYawFromQuaternion(body.meshPose().orientation);
      if (!p.allFinite()) throw Error("body '" + body.name() + "' left the finite world at t = " + std::to_string(sim.time()));
      summary[b].min = summary[b].min.cwiseMin(p);
      summary[b].max = summary[b].max.cwiseMax(p);
      summary[b].rpy_min = summary[b].rpy_min.cwiseMin(rpy);
      summary[b].rpy_max = summary[b].rpy_max.cwiseMax(rpy);
    }
    if (csv.is_open() && (i + 1) % every == 0) recorder.writeRow(csv);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "scene " << o.scene << ": " << sim.hydro().bodies().size() << " bodies, " << steps << " steps of "
            << scene.dt << " s, " << scene.duration << " s simulated in " << wall << " s ("
            << (wall > 0 ? scene.duration / wall : 0.0) << "x real time; " << sim.hydro().threads()
            << " threads, " << cpu << " s of CPU, " << (cpu > 0 ? scene.duration / cpu : 0.0)
            << " simulated s per CPU s)\n";
  const double r2d = 180.0 / kPi;
  for (std::size_t b = 0; b < summary.size(); ++b) {
    const auto& body = *sim.hydro().bodies()[b];
    const Vec3 p = body.state().pose.position;
    const auto& s = summary[b];
    std::cout << "  " << body.name() << ": final CG (" << p.x() << ", " << p.y() << ", " << p.z() << ") m; heave range ["
              << s.min.z() << ", " << s.max.z() << "] m; roll range [" << s.rpy_min.x() * r2d << ", "
              << s.rpy_max.x() * r2d << "] deg; pitch range [" << s.rpy_min.y() * r2d << ", " << s.rpy_max.y() * r2d
              << "] deg\n";
  }
  for (const auto& r : sim.rollDampingReports())
    std::cout << "  " << r.body << ": " << (r.natural_period ? "at its natural roll period, " : "")
              << describeIkedaRollDamping(r.estimate);
  if (csv.is_open()) std::cout << "time series written to " << o.out << "\n";
  return 0;
}

const bool registered = registerCommand({"run", "Run a scene and write its time series as CSV",
                                         [](CLI::App& app) -> CommandRunner {
                                           auto o = std::make_shared<Options>();
                                           app.add_option("scene", o->scene, "Scene JSON file")->required();
                                           app.add_option("--out", o->out, "CSV output file");
                                           app.add_option("--duration", o->duration, "Override the duration, s");
                                           app.add_option("--threads", o->threads,
                                                          "Threads for the bodies' force models (0: one per "
                                                          "hardware thread; default: the scene's)");
                                           return [o] { return run(*o); };
                                         }});

}  // namespace
}  // namespace bhydro::cli
