// bhydro stability SCENE.json --body NAME [--heel 0:80:2] [--axis roll|auto] [--flooded C1,C2]
//                  [--method lost-buoyancy|added-weight] --out FILE.json [--no-plot]
// The GZ curve free to sink and trim, the (damaged) equilibrium, GM and the IS Code 2008 general
// criteria of one body of a scene (docs/cli.md, docs/theory-stability.md); FILE.png beside it.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro/stability.h"
#include "cli_util.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Options {
  std::string scene;
  std::string body;
  std::string heel = "0:80:2";
  std::string axis = "roll";
  std::string flooded;
  std::string method = "lost-buoyancy";
  std::string out;
  bool no_plot = false;
  std::string script;
};

// "FROM:TO:STEP" in degrees -> angles in rad.
std::vector<double> parseHeelRange(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Error("--heel '" + text + "': " + why + " (FROM:TO:STEP in degrees, e.g. 0:80:2)");
  };
  std::vector<double> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) throw bad("'" + item + "' is not a number");
    parts.push_back(v);
  }
  if (parts.size() != 3) throw bad("expected three numbers");
  const double from = parts[0], to = parts[1], step = parts[2];
  if (!(step > 0.0)) throw bad("the step must be positive");
  if (!(to > from)) throw bad("TO must exceed FROM");
  if (from < -90.0 || to > 90.0) throw bad("the heel must stay within [-90, 90] deg");
  const double count = std::floor((to - from) / step + 1e-9);
  if (count > 10000) throw bad("more than 10000 angles");
  std::vector<double> heels;
  for (int i = 0; i <= static_cast<int>(count); ++i) heels.push_back((from + i * step) * kDeg);
  if (heels.back() < to * kDeg - 1e-9) heels.push_back(to * kDeg);
  if (heels.size() < 2) throw bad("need at least two angles");
  return heels;
}

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) names.push_back(item);
  return names;
}

std::string defaultScript() {
  const std::string built_from = std::string(BHYDRO_SOURCE_DIR) + "/validation/plot_stability.py";
  return std::filesystem::exists(built_from) ? built_from : "validation/plot_stability.py";
}

// The scene's body in world coordinates at its scene position: what the stability core takes.
StabilityDef stabilityDefinition(const SceneDef& scene, const BodySceneDef& body) {
  Pose placed;
  placed.position = body.position;
  placed.orientation = quaternionFromRollPitchYaw(body.orientation_deg.x() * kDeg, body.orientation_deg.y() * kDeg,
                                                  body.orientation_deg.z() * kDeg);
  StabilityDef d;
  d.hull = buildMesh(body.mesh);
  d.hull.transform(placed);
  d.mass = body.mass;
  d.cg = placed.toWorld(body.cg);
  d.density = scene.water.density;
  d.gravity = scene.water.gravity;
  d.compartments = body.flooding.compartments;
  for (auto& c : d.compartments) c.mesh.transform(placed);
  d.openings = body.flooding.openings;
  for (auto& o : d.openings) o.position = placed.toWorld(o.position);
  d.reference_point = body.position;
  return d;
}

int run(const Options& o) {
  const std::vector<double> heels = parseHeelRange(o.heel);
  if (o.axis != "roll" && o.axis != "auto") throw Error("--axis must be 'roll' or 'auto', got '" + o.axis + "'");
  if (o.method != "lost-buoyancy" && o.method != "added-weight")
    throw Error("--method must be 'lost-buoyancy' or 'added-weight', got '" + o.method + "'");
  const SceneDef scene = loadScene(o.scene);
  const BodySceneDef* body = nullptr;
  std::string names;
  for (const auto& b : scene.bodies) {
    if (b.name == o.body) body = &b;
    names += (names.empty() ? "" : ", ") + b.name;
  }
  if (!body) throw Error("scene '" + o.scene + "': no body named '" + o.body + "' (bodies: " + names + ")");
  StabilityDef def = stabilityDefinition(scene, *body);
  def.flooded = splitNames(o.flooded);
  def.method = o.method == "added-weight" ? FloodingMethod::AddedWeight : FloodingMethod::LostBuoyancy;
  def.axis = o.axis == "auto" ? HeelAxis::Auto : HeelAxis::Roll;
  StabilityResult r;
  try {
    StabilityAnalysis analysis(def);
    r = analysis.run(heels);
  } catch (const Error& e) {
    throw Error("scene '" + o.scene + "', body '" + o.body + "': " + e.what());
  }

  nlohmann::json j;
  j["scene"] = o.scene;
  j["body"] = o.body;
  j["axis"] = o.axis;
  j["axis_angle_deg"] = r.axis_angle / kDeg;
  j["method"] = def.flooded.empty() ? "intact" : o.method;
  j["flooded"] = def.flooded;
  j["total_mass"] = r.total_mass;
  nlohmann::json heel_deg = nlohmann::json::array(), gz = nlohmann::json::array(), sink = nlohmann::json::array(),
                 trim = nlohmann::json::array();
  for (const auto& p : r.curve) {
    heel_deg.push_back(p.heel / kDeg);
    gz.push_back(p.gz);
    sink.push_back(p.sinkage);
    trim.push_back(p.trim / kDeg);
  }
  j["heel_deg"] = heel_deg;
  j["gz"] = gz;
  j["sinkage"] = sink;
  j["trim_deg"] = trim;
  j["equilibrium"] = {{"sinkage", r.equilibrium.sinkage},
                      {"heel_deg", r.equilibrium.heel / kDeg},
                      {"trim_deg", r.equilibrium.trim / kDeg}};
  j["gm"] = r.gm;
  j["gm_definition"] = "dGZ/dphi at the equilibrium, free to sink and trim: corrected for free surfaces";
  if (std::isfinite(r.downflooding_angle)) {
    j["downflooding_angle_deg"] = r.downflooding_angle / kDeg;
    j["downflooding_opening"] = r.downflooding_opening;
  } else {
    j["downflooding_angle_deg"] = nullptr;
  }
  for (std::size_t i = 0; i < def.compartments.size(); ++i) j["water_volume"][def.compartments[i].name] = r.water_volume[i];
  j["criteria"] = nlohmann::json::array();
  for (const auto& c : r.criteria) {
    nlohmann::json jc = {{"name", c.name}, {"unit", c.unit}, {"required", c.required}, {"pass", c.pass},
                         {"source", c.source}};
    jc["value"] = std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json(nullptr);
    j["criteria"].push_back(jc);
  }
  {
    std::ofstream f(o.out);
    if (!f) throw Error("--out: cannot write '" + o.out + "'");
    f << j.dump(1) << "\n";
    if (!f) throw Error("--out: failed writing '" + o.out + "'");
  }
  std::cout << "GM " << r.gm << " m; equilibrium: sinkage " << r.equilibrium.sinkage << " m, heel "
            << r.equilibrium.heel / kDeg << " deg, trim " << r.equilibrium.trim / kDeg << " deg\n";
  for (const auto& c : r.criteria)
    std::cout << "  " << (c.pass ? "pass " : "FAIL ") << c.name << ": " << c.value << " " << c.unit << " (>= "
              << c.required << ")\n";

  if (!o.no_plot) {
    const std::filesystem::path png = std::filesystem::path(o.out).replace_extension(".png");
    const std::string script = o.script.empty() ? defaultScript() : o.script;
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + o.out + "' '" + png.string() + "'";
    if (std::system(cmd.c_str()) != 0)
      throw Error("the GZ plot " + png.string() + " was not drawn: '" + cmd +
                  "' failed (it needs /usr/bin/python3 with matplotlib, Debian's python3-matplotlib; --no-plot skips the plot). The JSON " + o.out +
                  " is written.");
    std::cout << "wrote " << o.out << " and " << png.string() << "\n";
  } else {
    std::cout << "wrote " << o.out << "\n";
  }
  return 0;
}

const bool registered = registerCommand(
    {"stability", "GZ curve, damaged equilibrium, GM and IS Code 2008 criteria of a scene's body",
     [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.add_option("scene", o->scene, "Scene file (JSON)")->required();
       app.add_option("--body", o->body, "Name of the body")->required();
       app.add_option("--heel", o->heel, "Heel angles FROM:TO:STEP, degrees (default 0:80:2)");
       app.add_option("--axis", o->axis, "Heel axis: roll (x) or auto (least stable waterplane axis)");
       app.add_option("--flooded", o->flooded, "Comma-separated damaged compartments (default: intact)");
       app.add_option("--method", o->method, "lost-buoyancy (open to the sea, default) or added-weight");
       app.add_option("--out", o->out, "Output JSON; the plot goes to the same name with .png")->required();
       app.add_flag("--no-plot", o->no_plot, "Do not draw the PNG");
       app.add_option("--script", o->script, "Plot script (default validation/plot_stability.py)");
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
