// The time-stepping engine seen from the host, the one header of the kernels library that
// the host includes: upload once, then per step compute the cell forces and advance the nodes;
// reductions only when a sample is asked for. Precision (double or float cell arithmetic) is
// chosen at construction (kernels/solver.cpp instantiates both). Its inputs are the plain
// arrays of common/model_arrays.hpp, and nothing here names Kokkos: a host file that includes
// it compiles with the host compiler whatever the kernels' backend.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "common/model_arrays.hpp"

namespace gbdvib {

// Reductions at one sampling step n: the configuration x(n) whose forces were just computed,
// and the velocities on both sides of it. The kinetic energy ½ m v(n−½)·v(n+½) is the one
// for which the leapfrog energy balance is exact in the linear range (no oscillation with dt).
struct Sample {
  double strain_energy = 0;   // Σ Φ2 + Φ3 of intact bonds and angles (J per m)
  double kinetic_energy = 0;  // ½ Σ m v(n−½)·v(n+½) (J per m)
  double kinetic_energy_half = 0;  // ½ Σ m v(n+½)² (J per m): grows without bound in a blow-up
  double external_work = 0;   // work of the platens and confining loads on the body so far (J per m)
  double damping_dissipation = 0;  // J per m
  double rupture_energy = 0;  // energy held by bonds and angles when they ruptured (J per m)
  double top_force = 0;       // Σ internal y force on the top platen nodes (N per m)
  double bottom_force = 0;    // same on the bottom platen nodes (N per m)
  long long broken_bonds = 0;   // ruptured bonds: grain bonds by ε_r, interface bonds by contact
  long long broken_angles = 0;  // ruptured by ε_θ
  // Crack classes (docs/model.md, "Crack classes"): intra-granular tensile (grain bond, ε_r), intra-granular shear
  // (angle, ε_θ), inter-granular tensile / shear (interface bond by σ̄_n / by c − σ_n tan φ).
  long long intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;
  double friction_dissipation = 0;  // crack-face sliding (J per m)
  long long broken_cells = 0;  // cells with at least one ruptured bond or angle
  bool finite = true;
};

// Host copy of the evolving state (positions, velocities, rupture masks).
struct StateSnapshot {
  long long step = 0;
  double time = 0;
  std::vector<double> x, y, vx, vy;
  std::vector<std::uint32_t> rupture_mask;  // per cell, blocks in ModelArrays::blocks() order
  std::vector<double> shear_force;     // crack-face shear force per bond, same order (N per m)
};

// Everything that evolves, for a checkpoint: the state, the energy accounts per node and per
// cell, and the settings a protocol changes during a run. Restoring it continues bit for bit.
struct EngineCheckpoint {
  StateSnapshot state;
  std::vector<double> damp_diss;   // per node (J per m)
  std::vector<double> work_ext;    // per held node (J per m)
  std::vector<double> work_load;   // per node, empty without confining loads or a damping frame (J per m)
  // per cell, block order (J per m): what its ruptures released, its crack faces' friction
  std::vector<double> rupture_energy, friction;
  std::vector<std::uint8_t> held_mask;     // per held node
  double damping = 0, load_scale = 0;
  bool crack_faces = false;  // any crack face acting (kept in the file; a restore needs no switch)
};

struct EngineOptions {
  double dt = 0;
  double damping = 0;
  // What the local damping acts against: rest (rate 0), or the platens' homogeneous stretch,
  // v_ref,y = damping_frame_rate × ramp scale × (y − damping_frame_y) (1/s at full rate; m).
  double damping_frame_rate = 0, damping_frame_y = 0;
  Precision precision = Precision::f64;
  ContactLaw contact;       // the crack-face and contact parameters
  // Skips by construction, each with results identical to running the kernel anyway:
  bool skip_angles = true;       // no angle kernel when every λ is zero
  bool skip_interfaces = true;   // no contact criterion in grain cells
  bool skip_crack_faces = true;  // no crack-face arithmetic in a cell without a ruptured bond
  // The schedule of step(): on a host backend, cells and nodes in tiles that stay in cache
  // (kernels/fused_step.hpp), the same bits as compute_forces() then advance(); off: those two.
  bool fuse_step = true;
  int tile_cells = 2048;  // cells per tile of the fused step
  // The nonlocal tensile reading's screen (kernels/nonlocal_screen.hpp): every cell takes its
  // average exactly each this many steps, and between them only where its bound does not clear
  // it; 0: the average everywhere every step. The same bits for any value (a cost, not a model).
  int nonlocal_refresh_steps = 64;
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual void compute_forces() = 0;        // cell kernels: slots and ruptures at x(n)
  virtual void advance(double scale) = 0;   // node kernels: x(n) → x(n+1)
  // advance() with the reductions of step n (after compute_forces()); the external work and
  // damping dissipation include step n.
  virtual Sample advance_sampled(double scale) = 0;
  // compute_forces() then advance(scale), as one pass where the backend can (same bits): the
  // step between samples, with nothing for the host to do between the two halves.
  virtual void step(double scale) {
    compute_forces();
    advance(scale);
  }
  // The node forces gathered from the slots of the last compute_forces() (N per m).
  virtual void node_forces(std::vector<double>& fx, std::vector<double>& fy) const = 0;
  // Replaces positions, velocities and rupture masks (sizes must match the model).
  virtual void set_state(const StateSnapshot& s) = 0;
  virtual void keep_good_state(long long step, double time) = 0;  // device-side backup
  virtual StateSnapshot good_state() const = 0;
  virtual StateSnapshot current_state(long long step, double time) const = 0;
  // Where a blow-up shows: the first node with a non-finite position or velocity, else the
  // node of largest speed; its speed (m/s).
  virtual void locate_blowup(int& node, double& speed) const = 0;
  virtual bool runs_angle_kernel() const = 0;
  // Whether crack faces act anywhere: a cell holds a ruptured bond (or the skip is off).
  // Decided in the cell kernel per cell; this asks the device (a reduction), for tests and files.
  virtual bool crack_faces_active() const = 0;
  // Protocol changes between steps: local damping α; the factor on the confining loads; the
  // held components of the held nodes (BoundaryArrays::held order), e.g. the SFUT's release.
  virtual void set_damping(double alpha) = 0;
  virtual void set_load_scale(double s) = 0;
  virtual void set_held_masks(const std::vector<std::uint8_t>& mask) = 0;
  // The prescribed velocities of the held components (per held node, m/s at full rate), e.g.
  // the SFUT's retreating wall; not in the checkpoint: the protocol sets them again.
  virtual void set_held_velocities(const std::vector<double>& vx, const std::vector<double>& vy) = 0;
  // Σ internal y force on the top and bottom platen nodes from the last compute_forces()
  // (N per m): a cheap check between samples (the SFUT's release).
  virtual void platen_forces(double& top, double& bottom) = 0;
  // The peak of the axial stress σ = sign · (top − bottom)/(2 width) over every step, kept on the
  // device: track_peak() after each compute_forces() (one single-item kernel, no host round
  // trip), with the strain of that step; peak() reads it back (at samples). set_peak() restores
  // it (restart).
  virtual void track_peak(double sign_over_2width, double strain) = 0;
  virtual void peak(double& stress, double& strain) const = 0;
  virtual void set_peak(double stress, double strain) = 0;
  // The nonlocal screen's record since the engine was made: the averages the force passes took,
  // summed over the interface cells, and the interface cells times the force passes (−1, −1
  // without the screen).
  virtual void nonlocal_screen_record(long long& taken, long long& cell_passes) const {
    taken = cell_passes = -1;
  }
  virtual EngineCheckpoint checkpoint(long long step, double time) const = 0;
  virtual void restore(const EngineCheckpoint& c) = 0;
};

std::unique_ptr<Engine> make_engine(const ModelArrays& model, const BoundaryArrays& bc,
                                    const EngineOptions& opt);

// The kernels' execution space, started once per process before the first Engine and ended
// after the last. A scope that finds it started leaves it to its owner (a study run from a
// test program, whose main started it).
class KernelScope {
 public:
  KernelScope();
  KernelScope(int& argc, char* argv[]);  // takes the --kokkos-… arguments
  ~KernelScope();
  KernelScope(const KernelScope&) = delete;
  KernelScope& operator=(const KernelScope&) = delete;

 private:
  bool owner_ = false;
};

// The execution space's concurrency (threads of a host backend).
int kernel_concurrency();

// The order of the kernels' per-cell arrays and force slots (common/cell_layout.hpp): their
// execution space's natural layout. The host builds the node → slot CSR in it
// (ModelArrays::cell_order); make_engine refuses a model built in another.
CellOrder kernel_cell_order();

}  // namespace gbdvib
