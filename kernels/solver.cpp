// The Engine on the Kokkos execution space, for Real = double and Real = float: uploads the
// host model once, runs the cell and node kernels each step, and the reductions at samples.
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <stdexcept>
#include <type_traits>

#include "cell_forces.hpp"
#include "cell_pack.hpp"
#include "det_reduce.hpp"
#include "device_transfer.hpp"
#include "engine.hpp"
#include "fused_step.hpp"
#include "nonlocal_plan.hpp"
#include "node_update.hpp"

namespace gbdvib {
namespace {

using namespace device_transfer;  // upload, download, copy_in, clone, upload_block, upload_materials

template <class Real>
class KokkosEngine final : public Engine {
 public:
  KokkosEngine(const ModelArrays& m, const BoundaryArrays& bc, const EngineOptions& opt)
      : opt_(opt), angles_(!opt.skip_angles || m.any_angle_stiffness()) {
    if (m.num_nodes() > std::size_t(1) << 30 || m.num_slots() > std::size_t(1) << 30)
      throw std::runtime_error("model too large for 32-bit indices");
    if (m.cell_order != kCellOrder)
      throw std::invalid_argument("make_engine: the model's force slots are in another cell order than the kernels' "
                                  "(ModelArrays::cell_order, kernel_cell_order())");
    const auto hb = m.blocks();
    for (int k = 0; k < 4; ++k) blocks_[k] = upload_block<Real>(*hb[k], m);
    interface_block_ = {false, false, true, true};
    const ContactLaw& gb = opt.contact;
    cp_.tensile_strength = Real(gb.tensile_strength);
    cp_.cohesion = Real(gb.cohesion);
    cp_.tan_phi = Real(std::tan(gb.friction_deg * M_PI / 180.0));
    cp_.k_n = Real(gb.k_n);
    cp_.k_s = Real(gb.k_s);
    cp_.joint_normal = gb.joint_normal;
    cp_.cell_stress = gb.cell_stress;
    if (gb.cell_stress && gb.nonlocal_length > 0.0 && m.tri_if.ncell + m.quad_if.ncell > 0) {
      const NonlocalPlan np = plan_nonlocal(m, gb.nonlocal_length);
      nl_.ptr = upload<int>("nonlocal_ptr", np.ptr);
      nl_.idx = upload<int>("nonlocal_idx", np.idx);
      nl_.scale = upload<Real>("nonlocal_scale", np.scale);
      const std::size_t n = np.scale.size();
      nl_.sxx = View1<Real>("nonlocal_sxx", n);
      nl_.sxy = View1<Real>("nonlocal_sxy", n);
      nl_.syy = View1<Real>("nonlocal_syy", n);
      nl_offset_ = {0, 0, 0, int(m.tri_if.ncell)};
      cp_.nonlocal = true;
      cp_.nonlocal_tensile_only = gb.nonlocal_tensile_only;
      cp_.shear_tension_cutoff = gb.shear_tension_cutoff;
      cp_.nonlocal_intact = gb.nonlocal_intact;
      if (gb.nonlocal_intact) {
        nl_.volume = upload<double>("nonlocal_volume", np.volume);
        nl_.broken = View1<int>("nonlocal_broken", n);
      }
      if (gb.nonlocal_tensile_only && opt.nonlocal_refresh_steps > 0) plan_screen(np);
    }
    mat_ = upload_materials<Real>(m.rupture);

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
    if (!bc.load_nodes.empty()) {
      std::vector<double> lx(m.num_nodes(), 0.0), ly(m.num_nodes(), 0.0);
      for (std::size_t k = 0; k < bc.load_nodes.size(); ++k) {
        lx[bc.load_nodes[k]] += bc.load_fx[k];
        ly[bc.load_nodes[k]] += bc.load_fy[k];
      }
      ns_.load_fx = upload<double>("load_fx", lx);
      ns_.load_fy = upload<double>("load_fy", ly);
      loaded_ = true;
    }
    has_work_load_ = loaded_ || opt_.damping_frame_rate != 0.0;
    if (has_work_load_) ns_.work_load = View1<double>("work_load", m.num_nodes());
    top_ = upload<int>("top_nodes", bc.top);
    bottom_ = upload<int>("bottom_nodes", bc.bottom);

    fx_slot_ = View1<Real>("fx_slot", m.num_slots());
    fy_slot_ = View1<Real>("fy_slot", m.num_slots());
    if constexpr (kPackCells) {
      if (opt_.fuse_step) plan_fused_step(m, hb, is_held);
    }
    keep_good_state(0, 0.0);
  }

  // The tiled step's plan and each block's cell-range kernel (the Views they hold are the
  // engine's for its whole life: restores copy into them).
  void plan_fused_step(const ModelArrays& m, const std::array<const CellBlockArrays*, 4>& hb,
                       const std::vector<char>& is_held) {
    std::array<TileBlock, 4> tb;
    for (std::size_t k = 0; k < 4; ++k) tb[k] = {int(hb[k]->ncell), hb[k]->N, int(hb[k]->slot_offset)};
    std::vector<char> is_free(is_held.size());
    for (std::size_t n = 0; n < is_held.size(); ++n) is_free[n] = !is_held[n];
    TilePlanOptions po;
    po.tile_cells = opt_.tile_cells;
    po.min_parts = 4 * ExecSpace().concurrency();  // enough parts for the dynamic schedule to even out
    po.align = kPackWidth;
    po.cell_order = kCellOrder;
    fused_.plan = plan_step_tiles(tb, m.slot_ptr, m.slot_idx, is_free, po);
    fused_.inline_ns = fused_.late_ns = ns_;  // the engine's node Views, over the plan's node lists
    fused_.inline_ns.free_nodes = upload<int>("tile_nodes", fused_.plan.tile_nodes);
    fused_.late_ns.free_nodes = upload<int>("late_nodes", fused_.plan.late_nodes);
    for (int k = 0; k < 4; ++k)
      with_kernel(k, [&](auto n, auto a, auto i, auto f) {
        fused_.cells[std::size_t(k)] = cell_range_kernel<decltype(n)::value, decltype(a)::value, decltype(i)::value,
                                                         decltype(f)::value>(blocks_[std::size_t(k)]);
      });
    fused_ready_ = true;
  }

  bool runs_angle_kernel() const override { return angles_; }

  void compute_forces() override {
    nonlocal_virials();
    for (int k = 0; k < 4; ++k) dispatch<false>(k);
  }

  // The nonlocal reading: every interface cell's virial at x(n), before the force pass reads
  // their averages (kernels/nonlocal_stress.hpp); with the screen, its bins' bounds
  // (kernels/nonlocal_screen.hpp), refreshed every opt_.nonlocal_refresh_steps passes.
  void nonlocal_virials() {
    if (!cp_.nonlocal) return;
    const bool refresh = nl_.screen.on && nl_clock_ % opt_.nonlocal_refresh_steps == 0;
    for (int k : {2, 3}) {
      const CellBlock<Real>& cb = blocks_[std::size_t(k)];
      if (cb.ncell == 0) continue;
      with_kernel(k, [&](auto n, auto a, auto i, auto f) {
        auto v = cell_kernel<decltype(n)::value, decltype(a)::value, false, decltype(i)::value, decltype(f)::value, true>(cb);
        v.nl_refresh = refresh;
        Kokkos::parallel_for("cell_virials", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell), v);
      });
    }
    if (!nl_.screen.on) return;
    const int nbin = int(nl_.screen.mode.extent(0));
    if (!refresh)  // a refresh step records no reach: its bins are not read
      Kokkos::parallel_for("screen_bins", Kokkos::RangePolicy<ExecSpace>(0, nbin), NonlocalScreenBins<Real>{nl_.screen});
    Kokkos::parallel_for("screen_near", Kokkos::RangePolicy<ExecSpace>(0, nbin),
                         NonlocalScreenNear<Real>{nl_.screen, refresh});
    ++nl_clock_;
    ++nl_passes_;
  }

  // The screen's bins and per-cell records (kernels/nonlocal_screen.hpp), from the plan.
  void plan_screen(const NonlocalPlan& np) {
    NonlocalScreen<Real>& sc = nl_.screen;
    const std::size_t n = np.bin_of.size(), nbin = np.bin_ptr.size() - 1;
    sc.on = true;
    sc.margin = Real(16.0 * (np.max_neighbours + 16) * double(std::numeric_limits<Real>::epsilon()));
    sc.bin_of = upload<int>("screen_bin_of", np.bin_of);
    sc.bin_ptr = upload<int>("screen_bin_ptr", np.bin_ptr);
    sc.bin_cells = upload<int>("screen_bin_cells", np.bin_cells);
    sc.near_ptr = upload<int>("screen_near_ptr", np.near_ptr);
    sc.near_bins = upload<int>("screen_near_bins", np.near_bins);
    std::vector<double> inv_v(n);
    for (std::size_t g = 0; g < n; ++g) inv_v[g] = 1.0 / np.volume[g];
    sc.inv_volume = upload<Real>("screen_inv_volume", inv_v);
    sc.s0xx = View1<Real>("screen_s0xx", n);
    sc.s0xy = View1<Real>("screen_s0xy", n);
    sc.s0yy = View1<Real>("screen_s0yy", n);
    sc.size0 = View1<Real>("screen_size0", n);
    sc.broken0 = View1<int>("screen_broken0", n);
    sc.a0xx = View1<Real>("screen_a0xx", n);
    sc.a0xy = View1<Real>("screen_a0xy", n);
    sc.a0yy = View1<Real>("screen_a0yy", n);
    sc.reach = View1<Real>("screen_reach", n);
    sc.bin_reach = View1<Real>("screen_bin_reach", nbin);
    sc.near_reach = View1<Real>("screen_near_reach", nbin);
    sc.mode = View1<int>("screen_mode", nbin);
    sc.averages = View1<int>("screen_averages", n);
  }

  void nonlocal_screen_record(long long& taken, long long& cell_passes) const override {
    if (!nl_.screen.on) {
      taken = cell_passes = -1;
      return;
    }
    const View1<int> av = nl_.screen.averages;
    const int n = int(av.extent(0));
    long long t = 0;
    Kokkos::parallel_reduce(
        "screen_record", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int g, long long& acc) { acc += av(g); },
        t);
    taken = t;
    cell_passes = nl_passes_ * n;
  }

  // Crack faces act in the cells with a ruptured bond (kernels/cell_forces.hpp): whether there
  // are any, counted on the device (a host call at events and checkpoints, not per step).
  bool crack_faces_active() const override {
    if (!opt_.skip_crack_faces) return true;
    long long n = 0;
    for (const auto& cb : blocks_) {
      if (cb.ncell == 0) continue;
      const View1<std::uint32_t> br = cb.rupture_mask;
      const std::uint32_t bonds = rupture_mask::bond_bits(cb.N * (cb.N - 1) / 2);
      long long nb = 0;
      Kokkos::parallel_reduce(
          "cells_with_faces", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
          KOKKOS_LAMBDA(const int c, long long& acc) { acc += (br(c) & bonds) != 0u; }, nb);
      n += nb;
    }
    return n > 0;
  }

  template <bool EnergyOnly>
  void dispatch(int k) {
    const CellBlock<Real>& cb = blocks_[k];
    if (cb.ncell == 0) return;
    with_kernel(k, [&](auto n, auto a, auto i, auto f) {
      run_cells<decltype(n)::value, decltype(a)::value, EnergyOnly, decltype(i)::value, decltype(f)::value>(cb);
    });
  }

  // Block k's cell kernel as four integral constants (N, WithAngles, WithInterfaces,
  // FacesEverywhere) passed to `visit`: what the scene and the skips compile in.
  template <class Visit>
  void with_kernel(int k, Visit&& visit) const {
    const bool iface = interface_block_[std::size_t(k)] || !opt_.skip_interfaces, faces = !opt_.skip_crack_faces;
    const auto on_faces = [&](auto n, auto a, auto i) {
      if (faces) visit(n, a, i, std::true_type{});
      else visit(n, a, i, std::false_type{});
    };
    const auto on_iface = [&](auto n, auto a) {
      if (iface) on_faces(n, a, std::true_type{});
      else on_faces(n, a, std::false_type{});
    };
    const auto on_angles = [&](auto n) {
      if (angles_) on_iface(n, std::true_type{});
      else on_iface(n, std::false_type{});
    };
    if (blocks_[std::size_t(k)].N == 3) on_angles(std::integral_constant<int, 3>{});
    else on_angles(std::integral_constant<int, 4>{});
  }

  void advance(double scale) override { run_nodes<false>(scale); }

  void step(double scale) override {
    if constexpr (kPackCells) {
      if (fused_ready_) {
        nonlocal_virials();
        if (opt_.damping > 0.0) fused_step<true>(scale);
        else fused_step<false>(scale);
        return;
      }
    }
    compute_forces();
    advance(scale);
  }

  template <bool Damped>
  void fused_step(double scale) {
    if (loaded_) fused_step_l<Damped, true>(scale);
    else fused_step_l<Damped, false>(scale);
  }

  // The free nodes as the unfused step's FreeNodeUpdate has them, over the plan's lists.
  template <bool Damped, bool Loaded>
  void fused_step_l(double scale) {
    using Free = FreeNodeUpdate<Real, Damped, false, Loaded>;
    const double alpha = Damped ? opt_.damping : 0.0;
    const double frame_rate = Damped ? scale * opt_.damping_frame_rate : 0.0, frame_y = Damped ? opt_.damping_frame_y : 0.0;
    fused_.run(Free{fused_.inline_ns, fx_slot_, fy_slot_, opt_.dt, alpha, load_scale_, frame_rate, frame_y},
               Free{fused_.late_ns, fx_slot_, fy_slot_, opt_.dt, alpha, load_scale_, frame_rate, frame_y});
    run_held<false, Loaded>(scale);
  }

  template <bool Sampled>
  void run_nodes(double scale) {
    if (loaded_) run_nodes_l<Sampled, true>(scale);
    else run_nodes_l<Sampled, false>(scale);
  }

  template <bool Sampled, bool Loaded>
  void run_nodes_l(double scale) {
    const int nfree = int(ns_.free_nodes.extent(0));
    const double frame_rate = scale * opt_.damping_frame_rate, frame_y = opt_.damping_frame_y;
    if (opt_.damping > 0.0) {
      Kokkos::parallel_for("free_node_update", Kokkos::RangePolicy<ExecSpace>(0, nfree),
                           FreeNodeUpdate<Real, true, Sampled, Loaded>{ns_, fx_slot_, fy_slot_, opt_.dt,
                                                                       opt_.damping, load_scale_, frame_rate,
                                                                       frame_y});
    } else {
      Kokkos::parallel_for("free_node_update", Kokkos::RangePolicy<ExecSpace>(0, nfree),
                           FreeNodeUpdate<Real, false, Sampled, Loaded>{ns_, fx_slot_, fy_slot_, opt_.dt, 0.0,
                                                                        load_scale_});
    }
    run_held<Sampled, Loaded>(scale);
  }

  template <bool Sampled, bool Loaded>
  void run_held(double scale) {
    const int nheld = int(ns_.held_nodes.extent(0));
    const double frame_rate = scale * opt_.damping_frame_rate, frame_y = opt_.damping_frame_y;
    if (nheld > 0)
      Kokkos::parallel_for("held_node_update", Kokkos::RangePolicy<ExecSpace>(0, nheld),
                           HeldNodeUpdate<Real, Sampled, Loaded>{ns_, fx_slot_, fy_slot_, opt_.dt, opt_.damping,
                                                                 scale, load_scale_, frame_rate, frame_y});
  }

  void set_damping(double alpha) override { opt_.damping = alpha; }
  void set_load_scale(double s) override { load_scale_ = s; }
  void set_held_masks(const std::vector<std::uint8_t>& mask) override {
    if (mask.size() != ns_.held_mask.extent(0))
      throw std::invalid_argument("set_held_masks: one mask per held node expected");
    copy_in(ns_.held_mask, mask, 0);
  }
  void set_held_velocities(const std::vector<double>& vx, const std::vector<double>& vy) override {
    if (vx.size() != ns_.held_vx.extent(0) || vy.size() != ns_.held_vy.extent(0))
      throw std::invalid_argument("set_held_velocities: one velocity per held node expected");
    copy_in(ns_.held_vx, vx, 0);
    copy_in(ns_.held_vy, vy, 0);
  }
  void platen_forces(double& top, double& bottom) override {
    top = platen_force(top_);
    bottom = platen_force(bottom_);
  }

  void track_peak(double sign_over_2width, double strain) override {
    const NodeState ns = ns_;
    const View1<Real> fys = fy_slot_;
    const View1<int> top = top_, bottom = bottom_;
    const View1<double> pk = peak_;
    // One work item sums both platens in a fixed order (the bits do not depend on the thread
    // count); a few hundred slot reads against the cell kernel's whole mesh.
    Kokkos::parallel_for(
        "track_peak", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(const int) {
          double ft = 0.0, fb = 0.0;
          for (int k = 0; k < int(top.extent(0)); ++k)
            for (int q = ns.slot_ptr(top(k)); q < ns.slot_ptr(top(k) + 1); ++q) ft += double(fys(ns.slot_idx(q)));
          for (int k = 0; k < int(bottom.extent(0)); ++k)
            for (int q = ns.slot_ptr(bottom(k)); q < ns.slot_ptr(bottom(k) + 1); ++q) fb += double(fys(ns.slot_idx(q)));
          const double stress = sign_over_2width * (ft - fb);
          if (stress > pk(0)) {
            pk(0) = stress;
            pk(1) = strain;
          }
        });
  }
  void peak(double& stress, double& strain) const override {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), peak_);
    stress = h(0);
    strain = h(1);
  }
  void set_peak(double stress, double strain) override {
    auto h = Kokkos::create_mirror_view(peak_);
    h(0) = stress;
    h(1) = strain;
    Kokkos::deep_copy(peak_, h);
  }

  EngineCheckpoint checkpoint(long long step, double time) const override {
    EngineCheckpoint c;
    c.state = current_state(step, time);
    c.damp_diss = download(ns_.damp_diss);
    c.work_ext = download(ns_.work_ext);
    if (has_work_load_) c.work_load = download(ns_.work_load);
    for (const auto& cb : blocks_) {
      const auto r = download(cb.rupture_energy), f = download(cb.friction);
      c.rupture_energy.insert(c.rupture_energy.end(), r.begin(), r.end());
      c.friction.insert(c.friction.end(), f.begin(), f.end());
    }
    c.held_mask = download(ns_.held_mask);
    c.damping = opt_.damping;
    c.load_scale = load_scale_;
    c.crack_faces = crack_faces_active();  // kept in the file; nothing reads it back
    return c;
  }

  void restore(const EngineCheckpoint& c) override {
    set_state(c.state);
    std::size_t ncell = 0;
    for (const auto& cb : blocks_) ncell += cb.ncell;
    if (c.damp_diss.size() != std::size_t(ns_.nnode) || c.work_ext.size() != ns_.work_ext.extent(0) ||
        c.work_load.size() != (has_work_load_ ? std::size_t(ns_.nnode) : 0) || c.rupture_energy.size() != ncell ||
        c.friction.size() != ncell || c.held_mask.size() != ns_.held_mask.extent(0))
      throw std::invalid_argument("restore: the checkpoint does not match the model's sizes");
    copy_in(ns_.damp_diss, c.damp_diss, 0);
    copy_in(ns_.work_ext, c.work_ext, 0);
    if (has_work_load_) copy_in(ns_.work_load, c.work_load, 0);
    std::size_t oc = 0;
    for (auto& cb : blocks_) {
      copy_in(cb.rupture_energy, c.rupture_energy, oc);
      copy_in(cb.friction, c.friction, oc);
      oc += cb.ncell;
    }
    copy_in(ns_.held_mask, c.held_mask, 0);
    opt_.damping = c.damping;
    load_scale_ = c.load_scale;
    keep_good_state(c.state.step, c.state.time);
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
    std::size_t ncell = 0, nbond = 0;
    for (const auto& cb : blocks_) {
      ncell += cb.ncell;
      nbond += cb.fs.size();
    }
    if (st.x.size() != nn || st.y.size() != nn || st.vx.size() != nn || st.vy.size() != nn ||
        st.rupture_mask.size() != ncell || (!st.shear_force.empty() && st.shear_force.size() != nbond))
      throw std::invalid_argument("set_state: the state does not match the model's sizes");
    copy_in(ns_.x, st.x, 0);
    copy_in(ns_.y, st.y, 0);
    copy_in(ns_.vx, st.vx, 0);
    copy_in(ns_.vy, st.vy, 0);
    nl_clock_ = 0;  // the screen's snapshot is of another state: the next pass refreshes it
    std::size_t oc = 0, ob = 0;
    for (auto& cb : blocks_) {
      copy_in(cb.rupture_mask, st.rupture_mask, oc);
      if (!st.shear_force.empty()) copy_in(cb.fs, st.shear_force, ob);
      else Kokkos::deep_copy(cb.fs, Real(0));
      oc += cb.ncell;
      ob += cb.fs.size();
    }
  }

  Sample advance_sampled(double scale) override {
    Sample s;
    for (int k = 0; k < 4; ++k) {
      dispatch<true>(k);
      s.strain_energy += sum_cells(blocks_[k].ncell, blocks_[k].energy);
      s.rupture_energy += sum_cells(blocks_[k].ncell, blocks_[k].rupture_energy);
      s.friction_dissipation += sum_cells(blocks_[k].ncell, blocks_[k].friction);
      count_broken(blocks_[k], s);
    }
    s.top_force = platen_force(top_);
    s.bottom_force = platen_force(bottom_);
    run_nodes<true>(scale);
    const NodeState ns = ns_;
    s.kinetic_energy = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.ke(n); });
    s.kinetic_energy_half = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.ke_half(n); });
    s.damping_dissipation = sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.damp_diss(n); }) +
                            s.friction_dissipation;
    s.external_work =
        sum_(int(ns.work_ext.extent(0)), KOKKOS_LAMBDA(const int k) { return ns.work_ext(k); });
    if (has_work_load_) s.external_work += sum_(ns.nnode, KOKKOS_LAMBDA(const int n) { return ns.work_load(n); });
    s.finite = std::isfinite(s.strain_energy) && std::isfinite(s.kinetic_energy_half) &&
               std::isfinite(s.top_force) && std::isfinite(s.bottom_force) &&
               std::isfinite(s.damping_dissipation) && std::isfinite(s.external_work);
    return s;
  }

  void keep_good_state(long long step, double time) override {
    const bool first = good_x_.extent(0) == 0;
    auto keep = [&](auto& dst, const auto& src, const char* label) {
      if (first) dst = clone(src, label);
      else Kokkos::deep_copy(dst, src);
    };
    keep(good_x_, ns_.x, "good_x");
    keep(good_y_, ns_.y, "good_y");
    keep(good_vx_, ns_.vx, "good_vx");
    keep(good_vy_, ns_.vy, "good_vy");
    for (int k = 0; k < 4; ++k) {
      keep(good_rupture_mask_[k], blocks_[k].rupture_mask, "good_rupture_mask");
      keep(good_fs_[k], blocks_[k].fs, "good_fs");
    }
    good_step_ = step;
    good_time_ = time;
  }

  StateSnapshot good_state() const override {
    std::array<View1<std::uint32_t>, 4> br;
    std::array<CellView<Real>, 4> fs;
    for (int k = 0; k < 4; ++k) {
      br[k] = good_rupture_mask_[k];
      fs[k] = good_fs_[k];
    }
    return snapshot(good_step_, good_time_, good_x_, good_y_, good_vx_, good_vy_, br, fs);
  }

  StateSnapshot current_state(long long step, double time) const override {
    std::array<View1<std::uint32_t>, 4> br;
    std::array<CellView<Real>, 4> fs;
    for (int k = 0; k < 4; ++k) {
      br[k] = blocks_[k].rupture_mask;
      fs[k] = blocks_[k].fs;
    }
    return snapshot(step, time, ns_.x, ns_.y, ns_.vx, ns_.vy, br, fs);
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
  template <int N, bool WithAngles, bool EnergyOnly, bool WithInterfaces, bool FacesEverywhere>
  void run_cells(const CellBlock<Real>& cb) {
    const auto f = cell_kernel<N, WithAngles, EnergyOnly, WithInterfaces, FacesEverywhere>(cb);
    if constexpr (kPackCells && !EnergyOnly) {
      using Pack = CellPackForces<Real, N, WithAngles, WithInterfaces, FacesEverywhere>;
      // an interface block's cells all have interface bonds: none would hold in a lane
      if (!interface_block_[block_index(cb)]) {
        Kokkos::parallel_for("cell_forces", Kokkos::RangePolicy<ExecSpace>(0, Pack::packs(cb.ncell)), Pack{f});
        return;
      }
    }
    Kokkos::parallel_for(EnergyOnly ? "cell_energy" : "cell_forces", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell), f);
  }

  // The fused step's kernel for a block's cells [b, e): packs of kPackWidth where run_cells
  // packs (b and e at multiples of it, or e the block's end: the plan aligns them), else one
  // cell at a time. Host backends only.
  template <int N, bool WithAngles, bool WithInterfaces, bool FacesEverywhere>
  std::function<void(int, int)> cell_range_kernel(const CellBlock<Real>& cb) {
    const auto f = cell_kernel<N, WithAngles, false, WithInterfaces, FacesEverywhere>(cb);
    if (!interface_block_[block_index(cb)]) {
      const CellPackForces<Real, N, WithAngles, WithInterfaces, FacesEverywhere> pack{f};
      return [pack](int b, int e) {
        for (int p = b / kPackWidth; p < (e + kPackWidth - 1) / kPackWidth; ++p) pack(p);
      };
    }
    return [f](int b, int e) {
      for (int c = b; c < e; ++c) f(c);
    };
  }

  std::size_t block_index(const CellBlock<Real>& cb) const { return std::size_t(&cb - blocks_.data()); }

  // Block cb's cell functor on the engine's state (every pass builds it here).
  template <int N, bool WithAngles, bool EnergyOnly, bool WithInterfaces, bool FacesEverywhere, bool VirialOnly = false>
  CellForces<Real, N, WithAngles, EnergyOnly, WithInterfaces, FacesEverywhere, VirialOnly> cell_kernel(
      const CellBlock<Real>& cb) const {
    return {cb, mat_, ns_.x, ns_.y, fx_slot_, fy_slot_, cp_, ns_.vx, ns_.vy, opt_.dt, nl_, nl_offset_[block_index(cb)]};
  }

  // Σ of a per-cell account. (The account is passed as its View: nvcc's host stub misprints the
  // type of a function that encloses an extended lambda and takes a pointer to a data member.)
  double sum_cells(int ncell, const View1<double>& v) {
    return sum_(ncell, KOKKOS_LAMBDA(const int c) { return v(c); });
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

  // Crack classes from the rupture masks. Integer sums are exact in any order: four 16-bit
  // fields would overflow, so two reductions of two 32-bit fields each.
  void count_broken(const CellBlock<Real>& cb, Sample& s) {
    if (cb.ncell == 0) return;
    const int nb = cb.N * (cb.N - 1) / 2;
    const View1<std::uint32_t> br = cb.rupture_mask, ifc = cb.iface;
    long long bonds = 0, classes = 0;
    Kokkos::parallel_reduce(
        "count_broken", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
        KOKKOS_LAMBDA(const int c, long long& acc) {
          const CellCracks k = cell_cracks(br(c), ifc(c), nb);
          acc += popcount(k.intra_tensile) + (static_cast<long long>(popcount(k.intra_shear)) << 32);
        },
        bonds);
    Kokkos::parallel_reduce(
        "count_broken_inter", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
        KOKKOS_LAMBDA(const int c, long long& acc) {
          const CellCracks k = cell_cracks(br(c), ifc(c), nb);
          acc += popcount(k.inter_tensile) + (static_cast<long long>(popcount(k.inter_shear)) << 32);
        },
        classes);
    long long cells = 0;
    Kokkos::parallel_reduce(
        "count_broken_cells", Kokkos::RangePolicy<ExecSpace>(0, cb.ncell),
        KOKKOS_LAMBDA(const int c, long long& acc) { acc += br(c) != 0u ? 1 : 0; }, cells);
    s.broken_cells += cells;
    s.intra_tensile += bonds & 0xffffffffLL;
    s.intra_shear += bonds >> 32;
    s.inter_tensile += classes & 0xffffffffLL;
    s.inter_shear += classes >> 32;
    s.broken_bonds = s.intra_tensile + s.inter_tensile + s.inter_shear;
    s.broken_angles = s.intra_shear;
  }

  static StateSnapshot snapshot(long long step, double time, const View1<double>& x, const View1<double>& y,
                                const View1<double>& vx, const View1<double>& vy,
                                const std::array<View1<std::uint32_t>, 4>& masks,
                                const std::array<CellView<Real>, 4>& fs) {
    StateSnapshot s;
    s.step = step;
    s.time = time;
    s.x = download(x);
    s.y = download(y);
    s.vx = download(vx);
    s.vy = download(vy);
    for (int k = 0; k < 4; ++k) {
      const auto b = download(masks[k]);
      s.rupture_mask.insert(s.rupture_mask.end(), b.begin(), b.end());
      const auto f = download(fs[k]);
      s.shear_force.insert(s.shear_force.end(), f.begin(), f.end());
    }
    return s;
  }

 private:
  EngineOptions opt_;
  bool angles_;
  std::array<CellBlock<Real>, 4> blocks_;  // ModelArrays::blocks() order
  std::array<bool, 4> interface_block_;
  ContactParams<Real> cp_;
  bool loaded_ = false;      // confining loads on some nodes
  bool has_work_load_ = false;  // work_load allocated: confining loads, or damping against the platens' stretch
  double load_scale_ = 0.0;  // their factor now (0 … 1 of the full pressure)
  MaterialTable<Real> mat_;
  NodeState ns_;
  View1<int> top_, bottom_;
  View1<double> peak_ = View1<double>("axial_stress_peak", 2);  // σ_peak (Pa), strain at it
  View1<Real> fx_slot_, fy_slot_;
  NonlocalStress<Real> nl_;               // the nonlocal reading's neighbourhoods and virials
  std::array<int, 4> nl_offset_ = {0, 0, 0, 0};  // per block: its first cell in nl_'s index
  long long nl_clock_ = 0;   // the screen's passes since its last snapshot could be trusted (0: refresh next)
  long long nl_passes_ = 0;  // the screen's passes since the engine was made (its record)
  FusedStep fused_;           // the tiled step's plan (host backends, fuse_step)
  bool fused_ready_ = false;
  View1<double> good_x_, good_y_, good_vx_, good_vy_;
  std::array<View1<std::uint32_t>, 4> good_rupture_mask_;
  std::array<CellView<Real>, 4> good_fs_;
  long long good_step_ = 0;
  double good_time_ = 0;
  DetSum sum_;
};

}  // namespace

std::unique_ptr<Engine> make_engine(const ModelArrays& model, const BoundaryArrays& bc,
                                    const EngineOptions& opt) {
  if (opt.precision == Precision::f32) return std::make_unique<KokkosEngine<float>>(model, bc, opt);
  return std::make_unique<KokkosEngine<double>>(model, bc, opt);
}

CellOrder kernel_cell_order() { return kCellOrder; }

}  // namespace gbdvib
