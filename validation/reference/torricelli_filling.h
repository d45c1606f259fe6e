// Torricelli filling of compartment 0 of a body held fixed in calm water (issue 10), shared by
// tests/flooding_scene_test.cpp and the `bhydro validate` case flood_torricelli: quasi-steady
// Bernoulli through a bottom orifice of area a at depth h_out, A_c dh/dt = C_d a sqrt(2 g (h_out - h)),
//   sqrt(h_out - h) = sqrt(h_out - h0) - C_d a sqrt(2 g) t / (2 A_c)   (here h0 = 0),
// h the water height above the hole. Steps the simulation until the compartment holds 95 % of its
// final water A_c h_out and compares the simulated level with the law at every substep.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/flooding.h"
#include "bhydro/hydro_world.h"
#include "bhydro/scene.h"

namespace bhydro::reference {

struct TorricelliFillingDef {
  double compartment_area = 0.0;     // m^2, A_c (a prismatic compartment)
  double hole_area = 0.0;            // m^2, a
  double discharge_coefficient = 0.6;  // C_d
  double hole_depth = 0.0;           // m, h_out, hole below calm water (the mesh origin is held on it)
  double max_time = 200.0;           // s, an Error if not 95 % full by then
  int sample_every = 0;              // substeps between recorded samples (0: none)
};

struct TorricelliFilling {
  double worst_relative_error = 0.0;  // max |h - h_exact| / h_exact over the substeps
  double summed_flow_volume = 0.0;    // m^3, sum of opening 0's flow x dt
  double volume = 0.0;                // m^3 on board at the end
  int steps = 0;
  double time = 0.0;                  // s, at the end
  std::vector<double> t, h, h_exact;  // samples (m, above the hole)
};

inline TorricelliFilling runTorricelliFilling(Simulation& sim, const TorricelliFillingDef& d) {
  FloodingModel* m = sim.hydro().bodies()[0]->findForceModel<FloodingModel>();
  if (!m) throw Error("Torricelli filling: the body has no flooding model");
  const double g = -sim.scene().gravity.z(), dt = sim.scene().dt, h_out = d.hole_depth;
  const double k = d.discharge_coefficient * d.hole_area * std::sqrt(2 * g) / (2 * d.compartment_area);
  TorricelliFilling r;
  while (m->compartment(0).volume < 0.95 * d.compartment_area * h_out) {
    sim.step();
    r.summed_flow_volume += m->openingFlow(0) * dt;
    ++r.steps;
    const double t = sim.time();
    const double h = m->compartment(0).level + h_out;
    const double exact = h_out - std::pow(std::sqrt(h_out) - k * t, 2);
    r.worst_relative_error = std::max(r.worst_relative_error, std::abs(h - exact) / exact);
    if (d.sample_every > 0 && r.steps % d.sample_every == 0) {
      r.t.push_back(t), r.h.push_back(h), r.h_exact.push_back(exact);
    }
    if (t > d.max_time) throw Error("Torricelli filling: the compartment is not 95 % full after " + std::to_string(t) + " s");
  }
  r.volume = m->compartment(0).volume;
  r.time = sim.time();
  return r;
}

}  // namespace bhydro::reference
