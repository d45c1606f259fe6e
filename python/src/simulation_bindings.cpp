// bhydro.Simulation (scenes: build, step, states, wrenches, Python force models, whole runs as
// the CSV's columns) and bhydro.rao (bhydro rao).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/rao_analysis.h"
#include "bindings.h"
#include "simulation_handle.h"

namespace bhydro::python {

SceneDef sceneArgument(const py::object& scene, const std::string& base_dir) {
  if (py::isinstance<py::dict>(scene)) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(scene));
    return parseScene(text, "<dict>", base_dir);
  }
  const std::string text = pathArgument(scene);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return parseScene(text, "<json text>", base_dir);
  return loadScene(text);
}

FloatingBody& SimulationHandle::body(const py::object& name_or_index) const {
  auto& bodies = sim->hydro().bodies();
  if (py::isinstance<py::int_>(name_or_index)) {
    const long i = name_or_index.cast<long>();
    if (i < 0 || i >= static_cast<long>(bodies.size()))
      throw Error("scene '" + sim->scene().source + "': there is no body " + std::to_string(i) + " (it has " +
                  std::to_string(bodies.size()) + ")");
    return *bodies[i];
  }
  const std::string name = py::str(name_or_index);
  if (FloatingBody* b = sim->hydro().findBody(name)) return *b;
  std::string names;
  for (const auto& b : bodies) names += (names.empty() ? "" : ", ") + b->name();
  throw Error("scene '" + sim->scene().source + "': there is no body '" + name + "' (bodies: " + names + ")");
}

namespace {

// A force model written in Python: callable(time, state) -> (force, moment) or 6 numbers, world
// axes, moment about the CG. Bullet calls it inside a substep, with the GIL released by
// Simulation.step and run, so it takes the GIL for the call.
class PythonForceModel : public ForceModel {
 public:
  PythonForceModel(py::function fn, std::string name) : fn_(std::move(fn)), name_(std::move(name)) {}
  ~PythonForceModel() override {
    py::gil_scoped_acquire gil;
    fn_ = py::function();
  }
  std::string name() const override { return name_; }
  Wrench compute(const ForceContext& context) override {
    py::gil_scoped_acquire gil;
    try {
      return toWrench(fn_(context.time, context.state));
    } catch (py::error_already_set& e) {
      throw Error("force model '" + name_ + "' (Python) at t = " + std::to_string(context.time) + " s: " + e.what());
    }
  }

 private:
  Wrench toWrench(const py::object& r) const {
    try {
      const auto items = r.cast<std::vector<py::object>>();
      Wrench w;
      if (items.size() == 2) {
        w.force = items[0].cast<Vec3>();
        w.moment = items[1].cast<Vec3>();
        return w;
      }
      if (items.size() == 6) {
        for (int k = 0; k < 3; ++k) w.force[k] = items[k].cast<double>();
        for (int k = 0; k < 3; ++k) w.moment[k] = items[k + 3].cast<double>();
        return w;
      }
    } catch (const py::cast_error&) {
    }
    throw Error("force model '" + name_ + "' (Python) returned " + std::string(py::repr(r)) +
                ": expected (force[3], moment[3]) or 6 numbers (N, N m)");
  }
  py::function fn_;
  std::string name_;
};

py::dict wrenchDict(const FloatingBody& b) {
  py::dict out;
  for (const auto& [name, w] : b.lastWrenches()) out[py::str(name)] = Vec6(w.asVector());
  return out;
}

// The rows of a run, exactly as `bhydro run` writes them (apps/bhydro/cmd_run.cpp): one after
// every `every`-th step, the step count and interval rounded the same way.
py::tuple runScene(SimulationHandle& h, std::optional<double> duration, std::optional<double> output_interval) {
  Simulation& sim = *h.sim;
  const SceneDef& scene = sim.scene();
  const double run_for = duration.value_or(scene.duration);
  const double interval = output_interval.value_or(scene.output_interval);
  if (!(run_for >= 0.0) || !std::isfinite(run_for)) throw Error("run: duration must be finite and >= 0");
  CsvRecorder recorder(sim.hydro());
  const std::size_t columns = recorder.columns().size();
  const long steps = std::lround(run_for / scene.dt);
  const long every = interval > 0.0 ? std::max(1L, std::lround(interval / scene.dt)) : 1L;
  std::vector<double> data;
  data.reserve(static_cast<std::size_t>(steps / every + 1) * columns);
  {
    py::gil_scoped_release release;
    for (long i = 0; i < steps; ++i) {
      sim.step();
      for (const auto& body : sim.hydro().bodies()) {
        if (!body->state().pose.position.allFinite())
          throw Error("body '" + body->name() + "' left the finite world at t = " + std::to_string(sim.time()));
      }
      if ((i + 1) % every == 0) {
        const std::vector<double> row = recorder.row();
        data.insert(data.end(), row.begin(), row.end());
      }
    }
  }
  const py::ssize_t rows = static_cast<py::ssize_t>(data.size() / std::max<std::size_t>(columns, 1));
  py::array_t<double> table({rows, static_cast<py::ssize_t>(columns)});
  std::copy(data.begin(), data.end(), table.mutable_data());
  return py::make_tuple(table, recorder.columns());
}

py::list table(const std::vector<Dof6>& rows) {
  py::list out;
  for (const auto& r : rows) out.append(py::cast(std::vector<double>(r.begin(), r.end())));
  return out;
}

py::dict harmonics(const HarmonicTable& t) {
  py::dict d;
  d["mean"] = table(t.mean);
  d["first_amplitude"] = table(t.first_amplitude);
  d["first_phase_deg"] = table(t.first_phase_deg);
  d["second_amplitude"] = table(t.second_amplitude);
  d["second_phase_deg"] = table(t.second_phase_deg);
  return d;
}

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<BodyState>(m, "BodyState", R"doc(
A rigid body's state as the force models see it, world axes: position (of the CG, m),
orientation (unit quaternion w, x, y, z), rpy (roll, pitch, yaw, rad, R = Rz Ry Rx), velocity
(of the CG, m/s), angular_velocity (rad/s). Each is a numpy array (a copy).)doc")
      .def_property_readonly(
          "position", [](const BodyState& s) { return Vec3(s.pose.position); }, "CG position, world, m (3).")
      .def_property_readonly("orientation",
                             [](const BodyState& s) {
                               const Quat& q = s.pose.orientation;
                               return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
                             },
                             "Orientation of the body axes, unit quaternion (w, x, y, z).")
      .def_property_readonly(
          "rpy", [](const BodyState& s) { return rollPitchYawFromQuaternion(s.pose.orientation); },
          "Roll, pitch, yaw, rad (R = Rz(yaw) Ry(pitch) Rx(roll), docs/conventions.md).")
      .def_property_readonly(
          "velocity", [](const BodyState& s) { return Vec3(s.linear_velocity); }, "CG velocity, world, m/s (3).")
      .def_property_readonly(
          "angular_velocity", [](const BodyState& s) { return Vec3(s.angular_velocity); },
          "Angular velocity, world axes, rad/s (3).")
      .def("__repr__", [](const BodyState& s) {
        return "<bhydro.BodyState position=" + std::string(py::repr(py::cast(Vec3(s.pose.position)))) + ">";
      });

  py::class_<SimulationHandle>(m, "Simulation", R"doc(
Simulation(scene, base_dir=".")

A scene built into a Bullet world with its hydrodynamics (bhydro run). `scene` is a path to a
scene JSON file (docs/scene-format.md), JSON text, or a dict of the same object (relative paths
in text or a dict resolve against base_dir). Every unknown key, wrong type or out-of-range value
raises bhydro.Error naming the field.

    sim = bhydro.Simulation("demos/scenes/seed_cylinder.json")
    sim.step(100)
    sim.state("cylinder").position)doc")
      .def(py::init([](const py::object& scene, const std::string& base_dir) {
             SceneDef def = sceneArgument(scene, base_dir);
             auto h = std::make_unique<SimulationHandle>();
             h->sim = std::make_unique<Simulation>(def);
             return h;
           }),
           py::arg("scene"), py::arg("base_dir") = ".")
      .def(
          "step",
          [](SimulationHandle& h, long n) {
            py::gil_scoped_release release;
            for (long i = 0; i < n; ++i) h.sim->step();
          },
          py::arg("n") = 1, "Advances n steps of the scene's dt (each one Bullet substep).")
      .def_property_readonly(
          "time", [](const SimulationHandle& h) { return h.sim->time(); }, "Simulated time, s.")
      .def_property_readonly(
          "dt", [](const SimulationHandle& h) { return h.sim->scene().dt; }, "The scene's step (Bullet substep), s.")
      .def_property_readonly(
          "duration", [](const SimulationHandle& h) { return h.sim->scene().duration; }, "The scene's duration, s.")
      .def_property_readonly(
          "bodies",
          [](const SimulationHandle& h) {
            std::vector<std::string> names;
            for (const auto& b : h.sim->hydro().bodies()) names.push_back(b->name());
            return names;
          },
          "Names of the floating bodies, in scene order.")
      .def(
          "state", [](const SimulationHandle& h, const py::object& body) { return h.body(body).state(); },
          py::arg("body"), "The BodyState of a floating body (name or index) now.")
      .def(
          "mass", [](const SimulationHandle& h, const py::object& body) { return h.body(body).mass(); },
          py::arg("body"), "A floating body's own (dry) mass, kg.")
      .def(
          "wrenches", [](const SimulationHandle& h, const py::object& body) { return wrenchDict(h.body(body)); },
          py::arg("body"), R"doc(
The wrench of each force component of a body over the last step: {component: array
[fx, fy, fz, mx, my, mz]} (N, N m; world axes, about the CG), the CSV's NAME.COMPONENT columns.)doc")
      .def(
          "force_models",
          [](const SimulationHandle& h, const py::object& body) {
            std::vector<std::string> names;
            for (const auto& fm : h.body(body).forceModels()) names.push_back(fm->name());
            return names;
          },
          py::arg("body"), "Names of a body's force components, in the order they are applied.")
      .def(
          "add_force_model",
          [](SimulationHandle& h, const py::object& body, py::function fn, const std::string& name) {
            if (name.empty() || name.find_first_of(" ,.") != std::string::npos)
              throw Error("add_force_model: the name '" + name + "' must be non-empty, without spaces, dots or commas");
            h.body(body).addForceModel(std::make_unique<PythonForceModel>(std::move(fn), name));
          },
          py::arg("body"), py::arg("model"), py::arg("name") = "python", R"doc(
add_force_model(body, model, name="python")

Adds a force component written in Python to a body: model(time, state) is called at the start
of every substep with the time (s) and the body's BodyState, and returns (force, moment), two
sequences of 3 (or 6 numbers): N and N m, world axes, moment about the CG. It is applied like
the built-in models (its wrench is in wrenches() and in run()'s columns NAME.<name>.fx ...).
An exception it raises stops the step with a bhydro.Error carrying its message.

    k = 5e3
    sim.add_force_model("buoy", lambda t, s: ((0, 0, -k * s.position[2]), (0, 0, 0)), "spring"))doc")
      .def_property_readonly(
          "columns", [](const SimulationHandle& h) { return CsvRecorder(h.sim->hydro()).columns(); },
          "The CSV columns of `bhydro run` for the bodies and force models present now.")
      .def(
          "row", [](const SimulationHandle& h) { return CsvRecorder(h.sim->hydro()).row(); },
          "The current values of the columns, as a list of floats.")
      .def("_run", &runScene, py::arg("duration") = py::none(), py::arg("output_interval") = py::none(),
           "(table [rows][columns], column names): the rows `bhydro run` writes.");

  m.def(
      "_rao",
      [](const py::object& scene_arg, const std::string& base_dir,
         std::vector<double> omega, std::vector<double> kr, std::optional<double> length, double steepness,
         double amplitude, int periods, int ramp_periods, int settle_periods, int threads, bool encounter) {
        const SceneDef scene = sceneArgument(scene_arg, base_dir);
        RaoSettings s;
        if (omega.empty() == kr.empty()) throw Error("rao: give exactly one of kR (with length) and omega");
        if (!kr.empty()) {
          if (!length || !(*length > 0.0)) throw Error("rao: kR needs length L (m), the length that k is multiplied by");
          for (double v : kr) {
            if (!(v > 0.0)) throw Error("rao: kR values must be positive");
            s.omega.push_back(dispersionOmega(v / *length, scene.water.depth, scene.water.gravity));
          }
        } else {
          s.omega = omega;
        }
        s.steepness = steepness;
        s.amplitude = amplitude;
        s.periods = periods;
        s.ramp_periods = ramp_periods;
        s.settle_periods = settle_periods;
        s.threads = threads;
        s.encounter_frequency = encounter;
        RaoResult r;
        {
          py::gil_scoped_release release;
          r = runRaoAnalysis(scene, s);
        }
        py::dict j;
        j["scene"] = scene.source;
        j["omega"] = r.omega;
        j["wavenumber"] = r.wavenumber;
        j["wave_amplitude"] = r.wave_amplitude;
        j["heading_deg"] = r.heading * 180.0 / kPi;
        j["dof"] = std::vector<std::string>{"surge", "sway", "heave", "roll", "pitch", "yaw"};
        j["time_convention"] = "exp(-i omega t); phases relative to the wave elevation at the origin";
        py::dict bodies;
        for (const auto& b : r.bodies) {
          py::dict jb;
          py::dict motion = harmonics(b.motion);
          motion["rao"] = table(b.rao);
          jb["motion"] = motion;
          py::dict forces;
          for (const auto& [name, t] : b.forces) forces[py::str(name)] = harmonics(t);
          if (!b.forces.empty()) jb["forces"] = forces;
          bodies[py::str(b.name)] = jb;
        }
        j["bodies"] = bodies;
        return j;
      },
      "bhydro rao's JSON object as a dict of lists (bhydro.rao converts them to arrays).");
}

}  // namespace bhydro::python
