#include "host/model/grain_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host/grains/stretch.hpp"

namespace gbdvib {

GrainSpec grain_spec_of(const CaseSpec& cs) {
  GrainSpec s;
  s.mean_size = cs.grains.mean_size;
  s.fractions = cs.mineral_fractions;
  s.seed = cs.grains.seed;
  s.heterogeneity = cs.grains.heterogeneity;
  s.aspect = cs.grains.aspect;
  s.direction_deg = cs.grains.direction_deg;
  return s;
}

void VoronoiInterfaces::normal(int a, int b, double& nx, double& ny) const {
  boundary_normal(g_, spec_, a, b, nx, ny);
}

double VoronoiInterfaces::boundary_length(const Mesh& mesh, const int* nodes, int N) const {
  const Stretch T(spec_);
  // the cell in the stretched space, and the distinct grains of its nodes with their seeds
  double cx[4], cy[4];
  for (int a = 0; a < N; ++a) T.map(mesh.x[nodes[a]], mesh.y[nodes[a]], cx[a], cy[a]);
  double area2 = 0.0;
  for (int a = 0; a < N; ++a) area2 += cx[a] * cy[(a + 1) % N] - cx[(a + 1) % N] * cy[a];
  const double orient = area2 >= 0 ? 1.0 : -1.0;
  std::vector<int> grains;
  for (int a = 0; a < N; ++a) grains.push_back(grain_of_node(nodes[a]));
  std::sort(grains.begin(), grains.end());
  grains.erase(std::unique(grains.begin(), grains.end()), grains.end());
  std::vector<double> sx(grains.size()), sy(grains.size());
  for (std::size_t k = 0; k < grains.size(); ++k) T.map(g_.seed_x[grains[k]], g_.seed_y[grains[k]], sx[k], sy[k]);

  double length = 0.0;
  for (std::size_t p = 0; p < grains.size(); ++p)
    for (std::size_t q = p + 1; q < grains.size(); ++q) {
      // bisector of seeds p, q: points m + t d, d ⟂ (q − p)
      const double mx = 0.5 * (sx[p] + sx[q]), my = 0.5 * (sy[p] + sy[q]);
      const double dx = -(sy[q] - sy[p]), dy = sx[q] - sx[p];
      double t0 = -1e300, t1 = 1e300;
      // keep n·(x) ≤ h: for each half-plane, the t range where m + t d satisfies it
      auto clip = [&](double nx, double ny, double h) {
        const double a = nx * dx + ny * dy, b = h - (nx * mx + ny * my);
        if (a == 0.0) {
          if (b < 0.0) t1 = t0 - 1.0;  // parallel and outside: empty
          return;
        }
        if (a > 0) t1 = std::min(t1, b / a);
        else t0 = std::max(t0, b / a);
      };
      for (int a = 0; a < N; ++a) {  // inside the convex cell: each edge's outward normal
        const int b = (a + 1) % N;
        const double ex = cx[b] - cx[a], ey = cy[b] - cy[a];
        const double nx = orient * ey, ny = -orient * ex;
        clip(nx, ny, nx * cx[a] + ny * cy[a]);
      }
      for (std::size_t r = 0; r < grains.size(); ++r) {  // nearer to p (and q) than to r
        if (r == p || r == q) continue;
        const double nx = sx[r] - sx[p], ny = sy[r] - sy[p];
        clip(nx, ny, 0.5 * (sx[r] * sx[r] + sy[r] * sy[r] - sx[p] * sx[p] - sy[p] * sy[p]));
      }
      if (t1 <= t0) continue;
      double ax, ay, bx, by;
      T.unmap(mx + t0 * dx, my + t0 * dy, ax, ay);
      T.unmap(mx + t1 * dx, my + t1 * dy, bx, by);
      length += std::hypot(bx - ax, by - ay);
    }
  return length;
}

GrainModel build_case_model(const CaseSpec& cs, const Mesh& mesh) {
  GrainModel gm;
  if (!cs.has_grains()) {
    gm.model = build_model(mesh, {cs.material}, std::vector<std::uint8_t>(mesh.num_cells(), 0), cs.elasticity);
    return gm;
  }
  gm.spec = grain_spec_of(cs);
  gm.grains = generate_grains(gm.spec, cs.thickness, cs.height);
  const std::vector<int> node_grain = grain_of_points(gm.grains, gm.spec, mesh.x, mesh.y);
  VoronoiInterfaces geo(gm.grains, gm.spec);
  geo.set_node_grains(&node_grain);
  gm.model = build_model(mesh, cs.minerals, node_grain, gm.grains.grain_mineral, cs.grain_boundary, &geo, cs.elasticity);
  return gm;
}

}  // namespace gbdvib
