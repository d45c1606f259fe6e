// Reading and writing difference-frequency QTFs (difference_qtf.h; docs/file-formats.md, "QTF"):
// bullet-hydro's JSON, WAMIT's .12d and NEMOH v3's OUT_QTFM_N.dat. Each reader converts to the
// conventions of difference_qtf.h (time factor exp(-i w t), SI units, per unit amplitudes) and
// throws bhydro::Error naming the file, the line and the value at fault.
#pragma once

#include <string>

#include "bhydro/difference_qtf.h"

namespace bhydro {

// ---- bullet-hydro JSON: {"format": "bhydro-qtf", "omega", "heading_deg", "reference_point",
// "density", "gravity", "re", "im"} with re/im [heading][i][j][6] ----
std::string differenceQtfToJsonString(const DifferenceQtf& qtf);
DifferenceQtf differenceQtfFromJsonString(const std::string& text, const std::string& source);

// ---- WAMIT .12d (WAMIT manual v7, sec. 4.12 "second-order difference-frequency forces"):
// header-free rows PER_i PER_j BETA_i BETA_j I Mod Pha Re Im, periods in s, headings and phase in
// degrees, values nondimensionalised by rho g L^k (k = 1 forces, 2 moments), exp(+i w t) (so
// conjugated here on both write and read). Rows with BETA_i != BETA_j (bidirectional pairs) are
// skipped on reading. ----
struct Wamit12dOptions {
  double ulen = 1.0;                 // m, WAMIT's ULEN
  double density = kDefaultDensity;  // kg/m^3, rho used to (non)dimensionalise
  double gravity = kDefaultGravity;  // m/s^2
};
void saveWamit12d(const DifferenceQtf& qtf, const std::string& path, const Wamit12dOptions& options = {});
DifferenceQtf loadWamit12d(const std::string& path, const Wamit12dOptions& options = {});

// ---- NEMOH v3 (results/QTF/OUT_QTFM_N.dat): a header line, then rows w1 w2 beta1 beta2 DOF
// Mod Pha Re Im with w in rad/s, beta and Pha in degrees, values over rho g, w1 >= w2 (the
// other half by T(w2, w1) = conj(T(w1, w2))), exp(-i w t) as ours (read as written). ----
void saveNemohQtf(const DifferenceQtf& qtf, const std::string& path);
DifferenceQtf loadNemohQtf(const std::string& path, double density = kDefaultDensity, double gravity = kDefaultGravity);

// ---- WEC-Sim BEMIO HDF5 (docs/file-formats.md, "QTF in BEMIO"): the layout WEC-Sim's
// writeBEMIOH5.m writes and its body class reads, /body1/hydro_coeffs/excitation/QTF1/Diff<dof>/
// {PER_i, BETA_i, BETA_j, Re_F_ij, Im_F_ij, PHS_F_ij}, the N x N matrix flattened column-major,
// dimensional, the first heading (WEC-Sim holds one); Sum<dof> as zeros; every heading exactly in
// /bullet_hydro/qtf. Saving adds the QTF to an existing BEMIO database file (`bhydro bem --out
// F.h5 --qtf F.h5`; refused when it holds a QTF already), or else creates a file of the QTF alone.
// Loading prefers /bullet_hydro/qtf, else reads the Diff groups (one heading, the frequencies
// 2 pi / PER_i sorted increasing). ----
void saveDifferenceQtfBemio(const DifferenceQtf& qtf, const std::string& path);
DifferenceQtf loadDifferenceQtfBemio(const std::string& path);

// By extension: .json, .12d (WAMIT, ULEN 1), .dat (NEMOH), .h5 / .hdf5 (BEMIO).
DifferenceQtf loadDifferenceQtf(const std::string& path);
void saveDifferenceQtf(const DifferenceQtf& qtf, const std::string& path);

}  // namespace bhydro
