// Assembles the small-strain stiffness at the reference configuration node block by node
// block: a bond (i, j) gives A e⊗e, an angle λ g gᵀ with g = ∂θ/∂x (docs/model.md, "Bond cells").
#include "host/model/stable_dt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "common/cell_layout.hpp"

namespace gbdvib {
namespace {

using Block = std::array<double, 4>;  // 2×2, row-major
struct Row {
  std::vector<int> nb;
  std::vector<Block> k;
  Block& at(int j) {
    for (std::size_t q = 0; q < nb.size(); ++q)
      if (nb[q] == j) return k[q];
    nb.push_back(j);
    k.push_back(Block{0, 0, 0, 0});
    return k.back();
  }
};

// K += s · a bᵀ for the 2-vectors a (at node p) and b (at node q).
void add_outer(std::vector<Row>& K, int p, int q, const double* a, const double* b, double s) {
  Block& blk = K[p].at(q);
  blk[0] += s * a[0] * b[0];
  blk[1] += s * a[0] * b[1];
  blk[2] += s * a[1] * b[0];
  blk[3] += s * a[1] * b[1];
}

template <int N>
void assemble_block(const HostModel& m, const CellBlockHost& b, std::vector<Row>& K, double joint_k_n) {
  using Topo = CellTopology<N>;
  for (std::size_t c = 0; c < b.ncell; ++c) {
    const int* nd = &b.nodes[c * N];
    for (int k = 0; k < Topo::NB; ++k) {
      const int i = nd[Topo::bi(k)], j = nd[Topo::bj(k)];
      const double l0 = b.l0[c * Topo::NB + k];
      const double A = std::max(b.A[c * Topo::NB + k], joint_k_n * b.Ac[c * Topo::NB + k]);
      const double e[2] = {(m.x[j] - m.x[i]) / l0, (m.y[j] - m.y[i]) / l0};
      const double me[2] = {-e[0], -e[1]};
      // gradient of r: −e at i, +e at j
      add_outer(K, i, i, me, me, A);
      add_outer(K, i, j, me, e, A);
      add_outer(K, j, i, e, me, A);
      add_outer(K, j, j, e, e, A);
    }
    for (int k = 0; k < Topo::NA; ++k) {
      const double lam = b.lambda[c * Topo::NA + k];
      if (lam == 0.0) continue;
      const int ce = nd[Topo::ac(k)], i = nd[Topo::ai(k)], kk = nd[Topo::ak(k)];
      const double ux = m.x[i] - m.x[ce], uy = m.y[i] - m.y[ce];
      const double wx = m.x[kk] - m.x[ce], wy = m.y[kk] - m.y[ce];
      const double u2 = ux * ux + uy * uy, w2 = wx * wx + wy * wy;
      const double gi[2] = {uy / u2, -ux / u2};   // −perp(u)/|u|²
      const double gk[2] = {-wy / w2, wx / w2};   //  perp(w)/|w|²
      const double gc[2] = {-gi[0] - gk[0], -gi[1] - gk[1]};
      const int nodes[3] = {i, ce, kk};
      const double* g[3] = {gi, gc, gk};
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) add_outer(K, nodes[p], nodes[q], g[p], g[q], lam);
    }
  }
}

std::vector<Row> assemble(const HostModel& m, double joint_k_n) {
  std::vector<Row> K(m.num_nodes());
  for (const CellBlockHost* b : m.blocks()) {
    if (b->N == 3) assemble_block<3>(m, *b, K, joint_k_n);
    else assemble_block<4>(m, *b, K, joint_k_n);
  }
  return K;
}

}  // namespace

std::vector<StiffnessEntry> stiffness_entries(const HostModel& m) {
  const std::vector<Row> K = assemble(m, 0.0);
  std::vector<StiffnessEntry> e;
  for (std::size_t n = 0; n < K.size(); ++n)
    for (std::size_t q = 0; q < K[n].nb.size(); ++q)
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
          e.push_back({int(2 * n) + r, 2 * K[n].nb[q] + c, K[n].k[q][2 * r + c]});
  return e;
}

double omega_max_gershgorin(const HostModel& m, double joint_k_n) {
  const std::vector<Row> K = assemble(m, joint_k_n);
  double w2 = 0.0;
  for (std::size_t n = 0; n < K.size(); ++n) {
    double rx = 0.0, ry = 0.0;
    for (const Block& b : K[n].k) {
      rx += std::abs(b[0]) + std::abs(b[1]);
      ry += std::abs(b[2]) + std::abs(b[3]);
    }
    w2 = std::max(w2, std::max(rx, ry) / m.mass[n]);
  }
  return std::sqrt(w2);
}

double omega_max_power(const HostModel& m, int iterations) {
  const std::vector<Row> K = assemble(m, 0.0);
  const std::size_t nn = K.size();
  // Power iteration on the symmetric M^-1/2 K M^-1/2, whose spectrum equals that of M⁻¹K.
  std::vector<double> v(2 * nn), w(2 * nn);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& a : v) a = u(rng);
  double lambda = 0.0;
  for (int it = 0; it < iterations; ++it) {
    double norm = 0.0;
    for (double a : v) norm += a * a;
    norm = std::sqrt(norm);
    for (double& a : v) a /= norm;
    for (std::size_t n = 0; n < nn; ++n) {
      double wx = 0.0, wy = 0.0;
      for (std::size_t q = 0; q < K[n].nb.size(); ++q) {
        const int j = K[n].nb[q];
        const Block& b = K[n].k[q];
        const double sj = 1.0 / std::sqrt(m.mass[j]);
        wx += (b[0] * v[2 * j] + b[1] * v[2 * j + 1]) * sj;
        wy += (b[2] * v[2 * j] + b[3] * v[2 * j + 1]) * sj;
      }
      const double sn = 1.0 / std::sqrt(m.mass[n]);
      w[2 * n] = wx * sn;
      w[2 * n + 1] = wy * sn;
    }
    lambda = 0.0;
    for (std::size_t r = 0; r < v.size(); ++r) lambda += v[r] * w[r];
    v.swap(w);
  }
  return std::sqrt(std::abs(lambda));
}

double stable_dt(const HostModel& m, double safety, double joint_k_n) {
  const double w = omega_max_gershgorin(m, joint_k_n);
  if (!(w > 0.0) || !std::isfinite(w)) throw std::runtime_error("stable_dt: the stiffness bound is not positive");
  return safety * 2.0 / w;
}

}  // namespace gbdvib
