// bhydro rao SCENE.json (--kR LIST --length L | --omega LIST) [--steepness H/L] [--periods N] --out FILE.json
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "bhydro/error.h"
#include "bhydro/rao_analysis.h"
#include "cli_util.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string scene;
  std::string kr;
  std::string omega;
  double length = std::nan("");  // m; NaN: not given
  double steepness = 0.01;
  double amplitude = 0.0;
  int periods = 10;
  int ramp_periods = 5;
  int settle_periods = 25;
  int threads = 0;
  bool encounter = false;
  std::string out;
};

nlohmann::json tableJson(const std::vector<Dof6>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : rows) j.push_back(std::vector<double>(r.begin(), r.end()));
  return j;
}

nlohmann::json harmonicJson(const HarmonicTable& t) {
  return {{"mean", tableJson(t.mean)},
          {"first_amplitude", tableJson(t.first_amplitude)},
          {"first_phase_deg", tableJson(t.first_phase_deg)},
          {"second_amplitude", tableJson(t.second_amplitude)},
          {"second_phase_deg", tableJson(t.second_phase_deg)}};
}

int run(const Options& o) {
  const SceneDef scene = loadScene(o.scene);
  RaoSettings s;
  if (o.kr.empty() == o.omega.empty()) throw Error("give exactly one of --kR (with --length) and --omega");
  if (!o.kr.empty()) {
    if (std::isnan(o.length)) throw Error("--kR needs --length L (m), the length that k is multiplied by");
    if (!(o.length > 0.0) || !std::isfinite(o.length)) {
      std::ostringstream s;
      s << "--length must be positive and finite (m), got " << o.length;
      throw Error(s.str());
    }
    for (double kr : parseList(o.kr, "--kR")) {
      if (!(kr > 0.0)) throw Error("--kR values must be positive");
      s.omega.push_back(dispersionOmega(kr / o.length, scene.water.depth, scene.water.gravity));
    }
  } else {
    s.omega = parseList(o.omega, "--omega");
  }
  s.steepness = o.steepness;
  s.amplitude = o.amplitude;
  s.periods = o.periods;
  s.ramp_periods = o.ramp_periods;
  s.settle_periods = o.settle_periods;
  s.threads = o.threads;
  s.encounter_frequency = o.encounter;
  const RaoResult r = runRaoAnalysis(scene, s, [](int done, int total) {
    std::cerr << "\rbhydro rao: " << done << "/" << total << " cases" << (done == total ? "\n" : "") << std::flush;
  });
  nlohmann::json j;
  j["scene"] = o.scene;
  j["omega"] = r.omega;
  j["wavenumber"] = r.wavenumber;
  j["wave_amplitude"] = r.wave_amplitude;
  j["heading_deg"] = r.heading * 180.0 / kPi;
  j["dof"] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  j["time_convention"] = "exp(-i omega t); phases relative to the wave elevation at the origin";
  for (const auto& b : r.bodies) {
    nlohmann::json jb;
    jb["motion"] = harmonicJson(b.motion);
    jb["motion"]["rao"] = tableJson(b.rao);
    for (const auto& [name, t] : b.forces) jb["forces"][name] = harmonicJson(t);
    j["bodies"][b.name] = jb;
  }
  for (const auto& jr : r.joints)
    j["joints"][jr.name] = {{"mean_power", jr.mean_power},
                            {"x_rel_amplitude", jr.x_rel_amplitude},
                            {"x_rel_phase_deg", jr.x_rel_phase_deg}};
  std::ofstream out(o.out);
  if (!out) throw Error("cannot write '" + o.out + "'");
  out << j.dump(1) << "\n";
  std::cout << "RAOs of " << r.bodies.size() << " bodies at " << r.omega.size() << " frequencies written to " << o.out
            << "\n";
  return 0;
}

const bool registered = registerCommand(
    {"rao", "RAOs, drift and second-order responses from regular-wave simulations", [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.add_option("scene", o->scene, "Scene JSON file")->required();
       app.add_option("--kR", o->kr, "Comma-separated k L values (with --length)");
       app.add_option("--length", o->length, "Length L for --kR, m");
       app.add_option("--omega", o->omega, "Comma-separated frequencies, rad/s");
       app.add_option("--steepness", o->steepness, "Wave steepness H / lambda (default 0.01)");
       app.add_option("--amplitude", o->amplitude, "Fixed wave amplitude, m (instead of the steepness)");
       app.add_option("--periods", o->periods, "Periods analysed (default 10)");
       app.add_option("--ramp-periods", o->ramp_periods, "Ramp length in periods (default 5)");
       app.add_option("--settle-periods", o->settle_periods, "Periods run before analysing (default 25)");
       app.add_option("--threads", o->threads, "Parallel cases (default: one per core)");
       app.add_flag("--encounter-frequency", o->encounter,
                    "Analyse at the encounter frequency of a drifting body (free in surge)");
       app.add_option("--out", o->out, "Output JSON file")->required();
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
