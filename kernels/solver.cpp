// The Engine on the Kokkos execution space, for Real = double and Real = float: uploads the
// host model once, runs the cell and node kernels each step, and the reductions at samples.
#include <cmath>
#include <string>
#include <stdexcept>

#include "cell_forces.hpp"
#include "det_reduce.hpp"
#include "engine.hpp"
#include "node_update.hpp"

namespace gbdvib {
namespace {

template <class T, class S>
View1<T> upload(const char* label, const std::vector<S>& src) {
  View1<T> v(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), src.size());
  auto h = Kokkos::create_mirror_view(v);
  for (std::size_t i = 0; i < src.size(); ++i) h(i) = T(src[i]);
  Kokkos::deep_copy(v, h);
  return v;
}

template <class T>
std::vector<T> download(const View1<T>& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<T> out(v.extent(0));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = h(i);
  return out;
}

template <class T>
View1<T> clone(const View1<T>& v, const char* label) {
  View1<T> c(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), v.extent(0));
  Kokkos::deep_copy(c, v);
  return c;
}

template <class Real>
CellBlock<Real> upload_block(const CellBlockHost& h, const HostModel& m) {
  CellBlock<Real> b;
  b.N = h.N;
  b.ncell = int(h.ncell);
  b.slot_offset = int(h.slot_offset);
  b.nodes = upload<int>("cell_nodes", h.nodes);
  b.l0 = upload<Real>("bond_l0", h.l0);
  b.A = upload<Real>("bond_A", h.A);
  const int nb = h.bonds_per_cell();
  std::vector<double> ex(h.l0.size()), ey(h.l0.size());
  for (std::size_t k = 0; k < h.l0.size(); ++k) {
    const int c = int(k / nb), bl = int(k % nb);
    const int i = h.nodes[c * h.N + (h.N == 3 ? CellTopology<3>::bi(bl) : CellTopology<4>::bi(bl))];
    const int j = h.nodes[c * h.N + (h.N == 3 ? CellTopology<3>::bj(bl) : CellTopology<4>::bj(bl))];
    ex[k] = (m.x[j] - m.x[i]) / h.l0[k];
    ey[k] = (m.y[j] - m.y[i]) / h.l0[k];
  }
  b.e0x = upload<Real>("bond_e0x", ex);
  b.e0y = upload<Real>("bond_e0y", ey);
  b.bond_mat = upload<std::uint8_t>("bond_mat", h.bond_mat);
  b.lambda = upload<Real>("angle_lambda", h.lambda);
  b.angle_mat = upload<std::uint8_t>("angle_mat", h.angle_mat);
  b.broken = View1<std::uint32_t>("cell_broken", h.ncell);
  b.released = View1<double>("cell_released", h.ncell);
  b.energy = View1<double>("cell_energy", h.ncell);
  return b;
}

template <class Real>
class KokkosEngine final : public Engine {
 public:
  KokkosEngine(const HostModel& m, const Constraints& bc, const EngineOptions& opt)
      : opt_(opt), angles_(!opt.skip_angles || m.any_angle_stiffness()) {
    if (m.num_nodes() > std::size_t(1) << 30 || m.num_slots() > std::size_t(1) << 30)
      throw std::runtime_error("model too large for 32-bit indices");
    tri_ = upload_block<Real>(m.tri, m);
    quad_ = upload_block<Real>(m.quad, m);
    std::vector<double> er, et;
    for (const auto& mat : m.materials) {
      er.push_back(mat.eps_r);
      et.push_back(mat.eps_theta);
    }
    mat_.eps_r = upload<Real>("eps_r", er);
    mat_.eps_theta = upload<Real>("eps_theta", et);

    ns_.nnode = int(m.num_nodes());
    ns_.x = upload<double>("x", m.x);
    ns_.y = upload<double>("y", m.y);
    ns_.vx = View1<double>("vx", m.num_nodes());
    ns_.vy = View1<double>("vy", m.num_nodes());
    ns_.mass = upload<double>("mass", m.mass);
    ns_.slot_ptr = upload<int>("slot_ptr", m.slot_ptr);
    ns_.slot_idx = upload<int>("slot_idx", m.slot_idx);
    std::vector<char> is_held(m.num_nodes(), 0);
    for (int n : bc.held) is_held[n] = 1;
    std::vector<int> free_nodes;
    for (std::size_t n = 0; n < m.num_nodes(); ++n)
      if (!is_held[n]) free_nodes.push_back(int(n));
    ns_.free_nodes = upload<int>("free_nodes", free_nodes);
    ns_.held_nodes = upload<int>("held_nodes", bc.held);
    ns_.held_mask = upload<std::uint8_t>("held_mask", bc.mask);
    ns_.held_vx = upload<double>("held_vx", bc.vx);
    ns_.held_vy = upload<double>("held_vy", bc.vy);
    ns_.work_ext = View1<double>("work_ext", bc.held.size());
    ns_.damp_diss = View1<double>("damp_diss", m.num_nodes());
    ns_.ke = View1<double>("ke", m.num_nodes());
    ns_.ke_half = View1<double>("ke_half", m.num_nodes());
    top_ = upload<int>("top_nodes", bc.top);
    bottom_ = upload<int>("bottom_nodes", bc.bottom);

    fx_slot_ = View1<Real>("fx_slot", m.num_slots());
    fy_slot_ = View1<Real>("fy_slot", m.num_slots());
    keep_good_state(0, 0.0);
  }

  bool runs_angle_kernel() const override { return angles_; }

  void compute_forces() override {
    if (angles_) {
      run_cells<3, true, false>(tri_);
      run_cells<4, true, false>(quad_);
    } else {
      run_cells<3, false, false>(tri_);
      run_cells<4, false, false>(quad_);
    }
  }

  void advance(double scale) override { run_nodes<false>(scale); }

  template <bool Sampled>
  void run_nodes(double scale) {
    const int nfree = int(ns_.free_nodes.extent(0)), nheld = int(ns_.held_nodes.extent(0));
    if (opt_.damping > 0.0) {
      Kokkos::parallel_for("free_node_update", Kokkos::RangePolicy<ExecSpace>(0, nfree),
                           FreeNodeUpdate<Real, true, Sampled>{ns_, fx_slot_, fy_slot_, opt_.dt, opt_.damping});
    } else {
      Kokkos::parallel_for("free_node_update", Kokkos::RangePolicy<ExecSpace>(0, nfree),
                           FreeNodeUpdate<Real, false, Sampled>{ns_, fx_slot_, fy_slot_, opt_.dt, 0.0});
    }
    if (nheld > 0)
      Kokkos::parallel_for("held_node_update", Kokkos::RangePolicy<ExecSpace>(0, nheld),
                           HeldNodeUpdate<Real, Sampled>{ns_, fx_slot_, fy_slot_, opt_.dt, opt_.damping, scale});
  }

  void node_forces(std::vector<double>& fx, std::vector<double>& fy) const override {
    View1<double> gx("gather_fx", ns_.nnode), gy("gather_fy", ns_.nnode);
    const NodeState ns = ns_;
    const View1<Real> fxs = fx_slot_, fys = fy_slot_;
    Kokkos::parallel_for(
        "gather_node_forces", Kokkos::RangePolicy<ExecSpace>(0, ns.nnode), KOKKOS_LAMBDA(const int n) {
          double a, b;
          gather_force(ns, fxs, fys, n, a, b);
          gx(n) = a;
          gy(n) = b;
        });
    fx = download(gx);
    fy = download(gy);
  }

  void set_state(const StateSnapshot& st) override {
    const std::size_t nn = std::size_t(ns_.nnode);
    if (st.x.size() != nn || st.y.size() != nn || st.vx.size() != nn || st.vy.size() != nn ||
        st.broken_tri.size() != std::size_t(tri_.ncell) || st.broken_quad.size() != std::size_t(quad_.ncell))
      throw std::invalid_argument("set_state: the state does not match the model's sizes");
    copy_in(ns_.x, st.x);
    copy_in(ns_.y, st.y);
    copy_in(ns_.vx, st.vx);
    copy_in(ns_.vy, st.vy);
    copy_in(tri_.broken, st.broken_tri);
    copy_in(quad_.broken, st.broken_quad);
  }

  template <class T>
  static void copy_in(const View1<T>& v, const std::vector<T>& src) {
    auto h = Kokkos::create_mirror_view(v);
    for (std::size_t i = 0; i < src.size(); ++i) h(i) = src[i];
    Kokkos::deep_copy(v, h);
  }

  Sample advance_sampled(double scale) override {
    Sample s;
    if (angles_) {
      run_cells<3, true, true>(tri_);
      run_cells<4, true, true>(quad_);
    } else {
      run_cells<3, false, true>(tri_);
      run_cells<4, false, true>(quad_);
    }
    s.strain_energy = sum_cells(tri_, &CellBlock<Real>::energy) + sum_cells(quad_, &CellBlock<Real>::energy);
    s.rupture_energy =
        sum_cells(tri_, &CellBlock<Real>::released) + sum_cells(quad_, &CellBlock<Real>::released);
    s.top_force = platen_force(top_);
    s.bottom_force = platen_force(bottom_);
    count_broken(tri_, 3, s);
    count_broken(quad_, 4, s);
    run_nodes<true>(scale);
    const NodeState ns = ns_;
    s.kinetic_energy = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.ke(n); });
    s.kinetic_energy_half = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.ke_half(n); });
    s.damping_dissipation = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.damp_diss(n); });
    s.external_work =
        sum_(int(ns.work_ext.extent(0)), KOKKOS_LAMBDA(const int k) { return ns.work_ext(k); });
    s.finite = std::isfinite(s.strain_energy) && std::isfinite(s.kinetic_energy_half) &&
               std::isfinite(s.top_force) && std::isfinite(s.bottom_force) &&
               std::isfinite(s.damping_dissipation) && std::isfinite(s.external_work);
    return s;
  }

  void keep_good_state(long long step, double time) override {
    if (good_x_.extent(0) == 0) {
      good_x_ = clone(ns_.x, "good_x");
      good_y_ = clone(ns_.y, "good_y");
      good_vx_ = clone(ns_.vx, "good_vx");
      good_vy_ = clone(ns_.vy, "good_vy");
      good_tri_ = clone(tri_.broken, "good_broken_tri");
      good_quad_ = clone(quad_.broken, "good_broken_quad");
    } else {
      Kokkos::deep_copy(good_x_, ns_.x);
      Kokkos::deep_copy(good_y_, ns_.y);
      Kokkos::deep_copy(good_vx_, ns_.vx);
      Kokkos::deep_copy(good_vy_, ns_.vy);
      Kokkos::deep_copy(good_tri_, tri_.broken);
      Kokkos::deep_copy(good_quad_, quad_.broken);
    }
    good_step_ = step;
    good_time_ = time;
  }

  StateSnapshot good_state() const override {
    return snapshot(good_step_, good_time_, good_x_, good_y_, good_vx_, good_vy_, good_tri_, good_quad_);
  }

  StateSnapshot current_state(long long step, double time) const override {
    return snapshot(step, time, ns_.x, ns_.y, ns_.vx, ns_.vy, tri_.broken, quad_.broken);
  }

  void locate_blowup(int& node, double& speed) const override {
    const auto x = download(ns_.x), y = download(ns_.y), vx = download(ns_.vx), vy = download(ns_.vy);
    node = -1;
    speed = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      const double s = std::sqrt(vx[n] * vx[n] + vy[n] * vy[n]);
      if (!std::isfinite(x[n]) || !std::isfinite(y[n]) || !std::isfinite(s)) {
        node = int(n);
        speed = s;
        return;
      }
      if (s > speed || node < 0) {
        speed = s;
        node = int(n);
      }
    }
  }

 // Helpers stay public: CUDA's extended lambdas may not live in private member functions.
  template <int N, bool WithAngles, bool EnergyOnly>
  void run_cells(const CellBlock<Real>& cb) {
    if (cb.ncell == 0) return;
    Kokkos::parallel_for(EnergyOnly ? "cell_energy" : "cell_forces",
                         Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
                         CellForces<Real, N, WithAngles, EnergyOnly>{cb, mat_, ns_.x, ns_.y,
                                                                      fx_slot_, fy_slot_});
  }

  double sum_cells(const CellBlock<Real>& cb, View1<double> CellBlock<Real>::*field) {
    const View1<double> v = cb.*field;
    return sum_(cb.ncell, KOKKOS_LAMBDA(const int c) { return v(c); });
  }

  double platen_force(const View1<int>& nodes) {
    const NodeState ns = ns_;
    const View1<Real> fys = fy_slot_;
    return sum_(int(nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
      const int n = nodes(k);
      double f = 0.0;
      for (int s = ns.slot_ptr(n); s < ns.slot_ptr(n + 1); ++s) f += double(fys(ns.slot_idx(s)));
      return f;
    });
  }

  void count_broken(const CellBlock<Real>& cb, int N, Sample& s) {
    const int nb = N * (N - 1) / 2;
    const std::uint32_t bond_bits = (1u << nb) - 1u;
    const View1<std::uint32_t> br = cb.broken;
    // Integer sums are exact in any order; bonds in the low 32 bits, angles in the high.
    long long packed = 0;
    Kokkos::parallel_reduce(
        "count_broken", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
        KOKKOS_LAMBDA(const int c, long long& acc) {
          const std::uint32_t m = br(c);
          long long b = 0, a = 0;
          for (int k = 0; k < 32; ++k) {
            if (!(m & (1u << k))) continue;
            if ((1u << k) & bond_bits) ++b;
            else ++a;
          }
          acc += b + (a << 32);
        },
        packed);
    s.broken_bonds += packed & 0xffffffffLL;
    s.broken_angles += packed >> 32;
  }

  static StateSnapshot snapshot(long long step, double time, const View1<double>& x,
                                const View1<double>& y, const View1<double>& vx,
                                const View1<double>& vy, const View1<std::uint32_t>& bt,
                                const View1<std::uint32_t>& bq) {
    StateSnapshot s;
    s.step = step;
    s.time = time;
    s.x = download(x);
    s.y = download(y);
    s.vx = download(vx);
    s.vy = download(vy);
    s.broken_tri = download(bt);
    s.broken_quad = download(bq);
    return s;
  }

 private:
  EngineOptions opt_;
  bool angles_;
  CellBlock<Real> tri_, quad_;
  MaterialTable<Real> mat_;
  NodeState ns_;
  View1<int> top_, bottom_;
  View1<Real> fx_slot_, fy_slot_;
  View1<double> good_x_, good_y_, good_vx_, good_vy_;
  View1<std::uint32_t> good_tri_, good_quad_;
  long long good_step_ = 0;
  double good_time_ = 0;
  DetSum sum_;
};

}  // namespace

std::unique_ptr<Engine> make_engine(const HostModel& model, const Constraints& bc,
                                    const EngineOptions& opt) {
  if (opt.precision == Precision::f32) return std::make_unique<KokkosEngine<float>>(model, bc, opt);
  return std::make_unique<KokkosEngine<double>>(model, bc, opt);
}

}  // namespace gbdvib
