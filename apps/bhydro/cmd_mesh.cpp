// bhydro mesh generate GENERATOR [--set KEY=VALUE ...] --out FILE.obj
// bhydro mesh check FILE: validation report (closed, orientation, degenerate triangles).
#include <iostream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "cli_util.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string generator;
  std::vector<std::string> set;
  std::string out;
  std::string check;
  double mass = 0.0;
  MeshTransformOptions transform;
};

int generate(const Options& o) {
  MeshSourceDef source;
  source.generator = o.generator;
  for (const auto& kv : o.set) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw Error("--set expects KEY=VALUE, got '" + kv + "'");
    try {
      source.params[kv.substr(0, eq)] = std::stod(kv.substr(eq + 1));
    } catch (const std::exception&) {
      throw Error("--set " + kv + ": the value is not a number");
    }
  }
  const TriangleMesh mesh = buildMesh(source);
  saveObj(mesh, o.out);
  std::cout << "wrote " << o.out << ": " << mesh.name << ", " << mesh.vertices.size() << " vertices, "
            << mesh.triangleCount() << " triangles, volume " << mesh.signedVolume() << " m^3\n";
  return 0;
}

int check(const Options& o) {
  MeshReport report;
  TriangleMesh mesh = loadMesh(o.check, &report);
  o.transform.apply(mesh);
  std::cout << o.check << ": " << mesh.vertices.size() << " vertices, " << mesh.triangleCount() << " triangles\n"
            << "  closed:             " << (report.closed ? "yes" : "no") << " (" << report.open_edges.size()
            << " open edges)\n"
            << "  welded vertices:    " << report.welded_vertices << "\n"
            << "  degenerate dropped: " << report.degenerate_dropped << "\n"
            << "  flipped:            " << (report.flipped ? "yes" : "no") << "\n"
            << "  enclosed volume:    " << mesh.signedVolume() << " m^3\n";
  for (const auto& w : report.warnings) std::cout << "  warning: " << w << "\n";
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  std::cout << "  z range:            " << lo.z() << " .. " << hi.z() << " m\n";
  warnAboutWaterplane(mesh, o.mass, kDefaultDensity, "mesh '" + o.check + "'");
  return 0;
}

const bool registered = registerCommand(
    {"mesh", "Generate hull meshes or check a mesh file", [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.require_subcommand(1);
       CLI::App* gen = app.add_subcommand("generate", "Write a generated hull as OBJ");
       gen->add_option("generator", o->generator,
                       "cylinder, seed_cylinder_1, seed_cylinder_2, sphere, box, wigley or ferry")
           ->required();
       gen->add_option("--set", o->set, "Generator parameter KEY=VALUE (repeatable)");
       gen->add_option("--out", o->out, "Output OBJ file")->required();
       CLI::App* chk = app.add_subcommand("check", "Validate a mesh file");
       chk->add_option("file", o->check, "Mesh file")->required();
       chk->add_option("--mass", o->mass, "Body mass, kg: warn when the displacement at z = 0 is far from it");
       o->transform.addTo(*chk);
       return [o, gen] { return gen->parsed() ? generate(*o) : check(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
