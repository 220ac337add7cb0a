// Platens for uniaxial compression and direct tension: the bottom face is held in y, the top
// face moves in y at the platen velocity (down for compression, up for tension). Rough platens
// also hold both faces in x (end friction); smooth ones let them slide, with one bottom node
// held in x so the specimen cannot drift sideways.
#include "protocol.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gbdvib {

Constraints make_platens(const Mesh& mesh, const CaseSpec& cs) {
  Constraints bc;
  double ymin = mesh.y.empty() ? 0.0 : mesh.y[0], ymax = ymin, xmin = mesh.x.empty() ? 0.0 : mesh.x[0], xmax = xmin;
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n) {
    ymin = std::min(ymin, mesh.y[n]);
    ymax = std::max(ymax, mesh.y[n]);
    xmin = std::min(xmin, mesh.x[n]);
    xmax = std::max(xmax, mesh.x[n]);
  }
  const double tol = 1e-6 * std::max(ymax - ymin, xmax - xmin);
  const bool compression = cs.test == TestKind::uniaxial_compression;
  bc.top_velocity = compression ? -cs.platen_velocity : cs.platen_velocity;
  bc.stress_sign = compression ? 1 : -1;
  bc.loaded_width = xmax - xmin;
  const bool rough = cs.platens == Platens::rough;
  int anchor = -1;  // smooth platens: the bottom node nearest the middle, held in x
  double best = 0.0;
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n) {
    const bool top = mesh.y[n] >= ymax - tol, bottom = mesh.y[n] <= ymin + tol;
    if (top) bc.top.push_back(int(n));
    if (bottom) {
      bc.bottom.push_back(int(n));
      const double d = std::abs(mesh.x[n] - 0.5 * (xmin + xmax));
      if (anchor < 0 || d < best) {
        anchor = int(n);
        best = d;
      }
    }
  }
  if (bc.top.empty() || bc.bottom.empty())
    throw std::runtime_error("platens: the mesh has no nodes on its top or bottom face");
  for (int n : bc.bottom) {
    bc.held.push_back(n);
    bc.mask.push_back(rough || n == anchor ? 3 : 2);
    bc.vx.push_back(0.0);
    bc.vy.push_back(0.0);
  }
  for (int n : bc.top) {
    bc.held.push_back(n);
    bc.mask.push_back(rough ? 3 : 2);
    bc.vx.push_back(0.0);
    bc.vy.push_back(bc.top_velocity);
  }
  return bc;
}

double ramp_scale(const CaseSpec& cs, double t) {
  if (cs.ramp_time <= 0.0 || t >= cs.ramp_time) return 1.0;
  return t / cs.ramp_time;
}

}  // namespace gbdvib
