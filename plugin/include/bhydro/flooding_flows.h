// The flow laws of flooding (docs/theory-flooding.md, "Openings"): Bernoulli's orifice law for
// holes, pipes and doors, and the weir formula for edges water spills over. Pure functions.
#pragma once

namespace bhydro {

// Orifice (Bernoulli with a discharge coefficient; Ruponen 2007):
//   Q = C_d a sign(dp) sqrt(2 |dp| / rho),
// dp = p_to - p_from (Pa) the pressure difference across it, Q (m^3/s) positive into `from`.
double orificeFlow(double discharge_coefficient, double area, double pressure_difference, double density);

// Flow per metre of crest over a sharp-crested weir (the weir formula, e.g. Chow, Open-Channel
// Hydraulics, 1959):
//   q = C_d (2/3) sqrt(2 g) (h_to^(3/2) - h_from^(3/2)),
// h_to, h_from (m) the heads of water above the crest on the two sides (negative: dry, taken as
// 0). With one side dry it is the free weir q = C_d (2/3) sqrt(2 g) h^(3/2) from the higher
// side; with both sides above the crest the difference drowns the weir smoothly to zero flow at
// equal levels (a simplification of Villemonte's 1947 submerged-weir law, documented). m^2/s,
// positive into `from`.
double weirFlowPerLength(double discharge_coefficient, double head_to, double head_from, double gravity);

}  // namespace bhydro
