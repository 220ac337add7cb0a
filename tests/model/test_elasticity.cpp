// The elasticity readings (docs/model.md, "Elasticity"), measured by a static solve of the
// assembled small-strain stiffness (host/model/stable_dt.hpp) on a homogeneous specimen compressed
// between smooth platens (uniaxial stress in plane strain): its modulus σ/ε_y and Poisson
// ratio −ε_x/ε_y against the closed forms. The continuum reading must give the plane-strain
// E/(1−μ²) and μ/(1−μ); the paper's formulas as printed the 2D rotation average of their own A
// and λ, which is 1.7–2.0 × that modulus. Nothing here reads A or λ: only forces and
// displacements of the solved specimen.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

#include "host/case/case_file.hpp"
#include "common/cell_layout.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"
#include "host/model/model.hpp"
#include "host/model/stable_dt.hpp"

using namespace gbdvib;

namespace {

struct Measured {
  double modulus, poisson;
  std::vector<double> u;  // the solved displacements (2 per node)
  double stress = 0;      // the applied axial stress (Pa; < 0 in compression)
  double mean_sum_sin2;  // of the cells' angles, from the mesh (for the paper's closed form)
};

constexpr double W = 0.010, H = 0.020;

// The static solve: modulus σ/ε_y and Poisson ratio −ε_x/ε_y of the model of a W × H specimen,
// compressed by 1e-6 m (delta < 0: pulled).
Measured solve(const HostModel& m, double W, double H, double size, double delta = 1e-6) {
  const int n = int(m.num_nodes()), ndof = 2 * n;
  const double tol = 1e-9 * size;
  // prescribed: bottom y = 0, top y = −δ, one bottom node x = 0 (smooth platens)
  std::vector<int> fixed(ndof, 0);
  std::vector<double> u(ndof, 0.0);
  int anchor = -1;
  for (int i = 0; i < n; ++i) {
    if (m.y[i] < tol) {
      fixed[2 * i + 1] = 1;
      if (anchor < 0) anchor = i;
    }
    if (m.y[i] > H - tol) {
      fixed[2 * i + 1] = 1;
      u[2 * i + 1] = -delta;
    }
  }
  fixed[2 * anchor] = 1;
  std::vector<int> free_index(ndof, -1);
  int nf = 0;
  for (int d = 0; d < ndof; ++d)
    if (!fixed[d]) free_index[d] = nf++;
  const auto entries = stiffness_entries(m);
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  for (const auto& e : entries) {
    if (free_index[e.row] < 0) continue;
    if (free_index[e.col] >= 0) t.emplace_back(free_index[e.row], free_index[e.col], e.value);
    else rhs[free_index[e.row]] -= e.value * u[e.col];
  }
  Eigen::SparseMatrix<double> K(nf, nf);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  EXPECT_EQ(solver.info(), Eigen::Success);
  const Eigen::VectorXd uf = solver.solve(rhs);
  for (int d = 0; d < ndof; ++d)
    if (free_index[d] >= 0) u[d] = uf[free_index[d]];
  // the top platen's reaction: Σ over its y rows of (K u)
  double Fy = 0.0;
  for (const auto& e : entries)
    if (m.y[e.row / 2] > H - tol && e.row % 2 == 1) Fy += e.value * u[e.col];
  // lateral strain from the mean x displacement of the left and right faces
  double ul = 0, ur = 0;
  int nl = 0, nr = 0;
  for (int i = 0; i < n; ++i) {
    if (m.x[i] < tol) ul += u[2 * i], ++nl;
    if (m.x[i] > W - tol) ur += u[2 * i], ++nr;
  }
  const double eps_y = -delta / H, eps_x = (ur / nr - ul / nl) / W;
  Measured r;
  r.modulus = (Fy / W) / eps_y;  // Fy < 0 (compression), eps_y < 0
  r.poisson = -eps_x / eps_y;
  r.u = u;
  r.stress = Fy / W;
  return r;
}

Measured compress(CellShape shape, double mu, Elasticity el, double size = 0.5e-3) {
  const Mesh mesh = mesh_rectangle(W, H, size, shape, MeshAlgorithm::delaunay);
  Material mat;
  mat.E = 10e9;
  mat.mu = mu;
  const HostModel m = build_model(mesh, {mat}, std::vector<std::uint8_t>(mesh.num_cells(), 0), el);
  Measured r = solve(m, W, H, size);
  // Σ sin²θ0 over a cell's angles, from the mesh's own geometry
  double sum = 0.0;
  int cells = 0;
  const auto add_cell = [&](const int* nd, int N) {
    double s = 0.0;
    for (int c = 0; c < N; ++c)
      for (int i = 0; i < N; ++i)
        for (int k = i + 1; k < N; ++k) {
          if (i == c || k == c) continue;
          const double ux = mesh.x[nd[i]] - mesh.x[nd[c]], uy = mesh.y[nd[i]] - mesh.y[nd[c]];
          const double wx = mesh.x[nd[k]] - mesh.x[nd[c]], wy = mesh.y[nd[k]] - mesh.y[nd[c]];
          const double cr = ux * wy - uy * wx;
          s += cr * cr / ((ux * ux + uy * uy) * (wx * wx + wy * wy));
        }
    sum += s;
    ++cells;
  };
  for (std::size_t c = 0; c < mesh.tri.size() / 3; ++c) add_cell(&mesh.tri[3 * c], 3);
  for (std::size_t c = 0; c < mesh.quad.size() / 4; ++c) add_cell(&mesh.quad[4 * c], 4);
  r.mean_sum_sin2 = sum / cells;
  return r;
}

double plane_strain_modulus(double E, double mu) { return E / (1 - mu * mu); }

// The closed forms average each cell over its orientations under a uniform strain (Voigt): an
// upper bound of the modulus. A Delaunay mesh's cells are each anisotropic, and its nodes relax
// from the uniform strain: measured −0.7 to −2.1 % below the bound at μ ≤ 0.2, more at μ 0.3
// where λ < 0 (−6 % triangles, −14 % quads). So: never above the bound, within 3 % of it at
// μ ≤ 0.2 (ν' within 0.015), within `soft_tol` at μ > 0.25 (ν' within 0.06).
void expect_within_relaxation(double ratio, double dnu, double mu, double soft_tol) {
  EXPECT_LE(ratio, 1.002) << "above the Voigt bound, mu " << mu;
  EXPECT_GT(ratio, mu <= 0.25 ? 0.97 : 1.0 - soft_tol) << "mu " << mu;
  EXPECT_LT(std::abs(dnu), mu <= 0.25 ? 0.015 : 0.06) << "mu " << mu;
}
double plane_strain_poisson(double mu) { return mu / (1 - mu); }

// The continuum reading on one cell shape: the plane-strain constants within the relaxation.
void expect_continuum(CellShape shape, std::initializer_list<double> mus, double soft_tol) {
  for (double mu : mus) {
    const Measured r = compress(shape, mu, Elasticity::continuum);
    std::printf("%s, continuum, mu %.2f: modulus %.5f GPa (closed form %.5f), nu %.5f (%.5f)\n",
                shape == CellShape::quad ? "quads" : "triangles", mu, r.modulus * 1e-9,
                plane_strain_modulus(10e9, mu) * 1e-9, r.poisson, plane_strain_poisson(mu));
    expect_within_relaxation(r.modulus / plane_strain_modulus(10e9, mu), r.poisson - plane_strain_poisson(mu), mu,
                             soft_tol);
  }
}

}  // namespace

TEST(Elasticity, ContinuumReadingGivesThePlaneStrainConstantsOnTriangles) {
  expect_continuum(CellShape::triangle, {0.15, 0.2, 0.3}, 0.07);
}

TEST(Elasticity, ContinuumReadingGivesThePlaneStrainConstantsOnQuads) {
  expect_continuum(CellShape::quad, {0.15, 0.3}, 0.15);
}

TEST(Elasticity, PaperReadingIsTheRotationAverageOfItsOwnConstants) {
  // The paper's A gives K = 3E/(4(1−2μ)) and G_2 = K/2; its λ (N = 3) adds Σλ sin²θ0/(2V) =
  // (1/12) 9E(1−4μ)/(2(1+μ)(1−2μ)) ⟨Σ sin²θ0⟩ of shear. 2D: E' = 4KG/(K+G), ν' = (K−G)/(K+G).
  for (double mu : {0.15, 0.2, 0.3}) {
    const double E = 10e9;
    const Measured r = compress(CellShape::triangle, mu, Elasticity::paper);
    const double K = 3 * E / (4 * (1 - 2 * mu));
    const double G = K / 2 + 9 * E * (1 - 4 * mu) / (2 * (1 + mu) * (1 - 2 * mu)) * r.mean_sum_sin2 / 12;
    const double Ep = 4 * K * G / (K + G), nup = (K - G) / (K + G);
    std::printf("triangles, paper, mu %.2f: modulus %.5f GPa = %.4f x E/(1-mu^2) (closed form %.5f), nu %.5f (%.5f)\n",
                mu, r.modulus * 1e-9, r.modulus / plane_strain_modulus(E, mu), Ep * 1e-9, r.poisson, nup);
    expect_within_relaxation(r.modulus / Ep, r.poisson - nup, mu, 0.12);
    EXPECT_GT(r.modulus / plane_strain_modulus(E, mu), 1.45) << "the printed formulas are about twice as stiff";
  }
}

TEST(Elasticity, GrainBoundaryLayerMakesTheModulusMeshIndependent) {
  // The paper's granite (continuum elasticity), 20 × 40 mm, seeds 1–3, static moduli at 1 and
  // 0.5 mm. The cell reading's boundary phase is one cell thick, so its share, and the
  // specimen's compliance, go with the mesh size; the layer reading's does not.
  double sum[2][2] = {{0, 0}, {0, 0}};  // [reading][mesh]
  const char* reading[2] = {"cell", "layer"};
  for (int rd = 0; rd < 2; ++rd)
    for (int seed = 1; seed <= 3; ++seed)
      for (int ms = 0; ms < 2; ++ms) {
        const double size = ms == 0 ? 1.0e-3 : 0.5e-3;
        const CaseSpec cs = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml",
                                      {"geometry.height_mm=40", "geometry.thickness_mm=20",
                                       "mesh.size_mm=" + std::to_string(size * 1e3), "grains.seed=" + std::to_string(seed),
                                       "model.elasticity=\"continuum\"",
                                       std::string("grain_boundary.stiffness=\"") + reading[rd] + "\""});
        const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
        const HostModel m = build_case_model(cs, mesh).model;
        sum[rd][ms] += solve(m, cs.thickness, cs.height, cs.mesh_size).modulus / 3;
      }
  for (int rd = 0; rd < 2; ++rd)
    std::printf("granite, %s reading: static modulus %.4f GPa at 1 mm, %.4f GPa at 0.5 mm (ratio %.4f)\n", reading[rd],
                sum[rd][0] * 1e-9, sum[rd][1] * 1e-9, sum[rd][0] / sum[rd][1]);
  EXPECT_NEAR(sum[1][0] / sum[1][1], 1.0, 0.015) << "layer reading";
  EXPECT_LT(sum[0][0] / sum[0][1], 0.97) << "the cell reading's modulus falls with the mesh size (its measured cause)";
}

TEST(Elasticity, TributaryContactAreaHasNoGrazingCornerTail) {
  // The paper's granite pulled (uniaxial stress, static): each interface bond's contact normal
  // stress σ_n = f_n |e·n|/A_c over the applied stress. With A_c the length of boundary in the
  // cell over N_cra ("boundary"), a boundary grazing a corner makes A_c tiny and σ_n huge: the
  // bonds that crack at ~1 % of σ_t (docs/model.md). The bond's own section ("tributary") has
  // no such tail. Measured (seed 1, 20 × 40 mm at 0.5 mm): 99th percentile about 3 against 30.
  double p99[2] = {0, 0};
  const char* reading[2] = {"tributary", "boundary"};
  for (int rd = 0; rd < 2; ++rd) {
    const CaseSpec cs = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/tension.toml",
                                  {"geometry.height_mm=40", "geometry.thickness_mm=20", "mesh.size_mm=0.5",
                                   std::string("grain_boundary.contact_area=\"") + reading[rd] + "\""});
    const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
    const HostModel m = build_case_model(cs, mesh).model;
    const Measured r = solve(m, cs.thickness, cs.height, cs.mesh_size, -1e-6);
    ASSERT_GT(r.stress, 0.0);
    std::vector<double> ratio;
    const CellBlockHost& b = m.tri_if;
    for (std::size_t c = 0; c < b.ncell; ++c)
      for (int k = 0; k < 3; ++k) {
        if (!(b.iface[c] >> k & 1u)) continue;
        const int i = b.nodes[3 * c + CellTopology<3>::bi(k)], j = b.nodes[3 * c + CellTopology<3>::bj(k)];
        const double l0 = b.l0[3 * c + k];
        const double ex = (m.x[j] - m.x[i]) / l0, ey = (m.y[j] - m.y[i]) / l0;
        const double fn = b.A[3 * c + k] * (ex * (r.u[2 * j] - r.u[2 * i]) + ey * (r.u[2 * j + 1] - r.u[2 * i + 1]));
        ratio.push_back(std::max(0.0, fn * b.c_n[3 * c + k]) / r.stress);  // tensile σ_n over the applied stress
      }
    ASSERT_GT(ratio.size(), 1000u);
    std::sort(ratio.begin(), ratio.end());
    p99[rd] = ratio[std::size_t(0.99 * double(ratio.size()))];
    std::printf("%s contact area: interface sigma_n / applied stress, 99th percentile %.3f, max %.3f (%zu bonds)\n",
                reading[rd], p99[rd], ratio.back(), ratio.size());
  }
  EXPECT_LT(p99[0], 6.0) << "tributary";
  EXPECT_GT(p99[1], 15.0) << "boundary: the grazing-corner tail";
}
