// The frequency-domain near-field drift terms of the disturbance potential alone (diffraction
// plus radiation), shared by tests/moving_body_terms_model_test.cpp and the `bhydro validate`
// case fig03_05_cylinder1_rao: each of Pinkster's terms (bem_near_field_drift.h) of the total
// potential minus the same term of the incident wave alone (zeta_I - x3 in the waterline, v_I in
// the velocity term, grad dPhi_I/dt in the motion term), which the time domain's clipped
// Froude-Krylov integration already carries (docs/theory.md, "Second-order terms of a moving
// body"). F1 = 0: the rotation term is left to the caller, who knows which first-order forces
// the time domain rotates. Per unit wave amplitude squared.
#pragma once

#include "bhydro/bem_near_field_drift.h"

namespace bhydro::reference {

inline bem::NearFieldDriftTerms disturbanceDriftTerms(const bem::NearFieldDrift& nf, const bem::FrequencyResult& r,
                                                      const bem::PanelVelocities& v, std::size_t heading,
                                                      const CVec6& xi) {
  const bem::NearFieldDriftTerms all = nf.drift(r, v, heading, xi, CVec6::Zero());
  bem::FrequencyResult incident_only = r;
  incident_only.diffraction_potential.setZero();
  incident_only.radiation_potential.setZero();
  bem::PanelVelocities incident_velocities = v;
  for (auto& m : incident_velocities.diffraction) m.setZero();
  for (auto& m : incident_velocities.radiation) m.setZero();
  for (auto& m : incident_velocities.edge_diffraction) m.setZero();
  for (auto& m : incident_velocities.edge_radiation) m.setZero();
  const bem::NearFieldDriftTerms incident = nf.drift(incident_only, incident_velocities, heading, xi, CVec6::Zero());
  bem::NearFieldDriftTerms out;
  out.waterline = all.waterline - incident.waterline;
  out.velocity = all.velocity - incident.velocity;
  out.motion = all.motion - incident.motion;
  return out;
}

}  // namespace bhydro::reference
