// The resolved case: every setting of a run in SI units, after the case file and the
// command line overrides were read and validated (host/case/case_file.cpp).
#pragma once
#include <string>
#include <vector>

#include "common/model_arrays.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib {

// One mineral (or the single material of a homogeneous case). SI units.
struct Material {
  std::string name = "feldspar";
  double E = 8.45e9;          // Young's modulus (Pa)
  double mu = 0.2;            // Poisson's ratio μ
  double rho = 2600.0;        // density (kg/m³)
  double eps_r = 3.6e-3;      // critical bond strain ε_r
  double eps_theta = 3.06e-3; // critical bond-angle strain ε_θ (rad)
  double angle_friction = 0;  // β: ε_θ + β × the compressive strain of the angle's bonds (ours; 0: the paper's)
  double angle_confinement = 0;  // β_c: ε_θ + β_c × the cell's confinement −σ_III/(2G) (ours; 0: none)
};

// The grain boundary (docs/model.md, "Grains and grain boundaries"; the paper's eq. 2.3–2.4) and the
// crack faces of ruptured bonds. SI units.
enum class NormalContact { bond, joint };  // crack-face normal stiffness: the bond's own A, or k_n
// The contact area A_c of an interface bond in σ_n = f·n/A_c, τ = f·s/A_c (docs/model.md):
// tributary: the bond's own section V/(N_b l0) (as for a grain bond's crack face); boundary:
// the length of grain boundary inside the cell over its number of interface bonds (the
// paper's A/N_cra read literally).
enum class ContactArea { tributary, boundary };
// How an interface bond's force f (along its reference direction e0) is read as the stress on
// the boundary (docs/model.md): force: its components over A_c, σ_n = f (e0·n)/A_c,
// τ = f |e0·s|/A_c (the paper's reading); traction: the traction σ·n of a bar of section A_c
// along e0, σ = (f/A_c) e0⊗e0, so σ_n = f (e0·n)²/A_c, τ = f |e0·n||e0·s|/A_c (the boundary cuts
// the bar obliquely, over A_c/|e0·n|): a bond grazing the boundary puts little stress across it;
// cell: the traction σ·n of the cell's stress σ (the virial of all its bonds, angles and faces
// over V), which is the continuum's for a homogeneous field (a bond's own force also carries
// the lattice's Poisson stretch, tension across a boundary parallel to the compression).
enum class ContactStress { force, traction, cell };
// The stiffness of an interface bond: cell: E_gb is the modulus of the whole interface bond
// (the boundary phase is one cell thick, so its share of the specimen goes with the mesh size);
// layer: the boundary is a layer of width w of modulus E_gb, in series with the two minerals
// over the rest of the cell (a stiffness per length of boundary, independent of the mesh).
enum class BoundaryStiffness { cell, layer };
struct GrainBoundary {
  double E = 7.11e9;              // E_gb (Pa)
  double mu = -1.0;               // μ_gb; < 0: the mean of the two minerals' μ
  double tensile_strength = 39.75e6;  // σ̄_n (Pa)
  double cohesion = 45e6;         // c (Pa)
  double friction_deg = 28.0;     // φ (degrees)
  double k_n = 10e6 / 1e-3;       // joint normal stiffness (Pa per m of closure): 10 MPa/mm
  double k_s = 1e3 / 1e-3;        // joint shear stiffness (Pa per m of sliding): 1 kPa/mm
  NormalContact normal_contact = NormalContact::bond;
  ContactArea contact_area = ContactArea::tributary;
  ContactStress contact_stress = ContactStress::force;
  BoundaryStiffness stiffness = BoundaryStiffness::layer;
  double width = 0.25e-3;         // w (m) of the layer reading: the paper's mesh size
  // The cell reading's stress averaged over the interface cells within this distance (m; ours,
  // docs/model.md "Grains and grain boundaries"); 0: each cell's own stress.
  double nonlocal_length = 0;
  // Which criteria read that average: both (false), or the tensile one only, the shear one
  // keeping the cell's own stress (true; grain_boundary.nonlocal_criteria = "tensile").
  bool nonlocal_tensile_only = false;
  // With "tensile": the shear envelope reads the cell's own σ_n only up to σ̄_n (Mohr-Coulomb
  // with a tension cut-off; grain_boundary.shear_tension_cutoff = true, ours).
  bool shear_tension_cutoff = false;
  // The average over the neighbours without a ruptured bond (grain_boundary.nonlocal_average =
  // "intact", ours) instead of over every neighbour ("all").
  bool nonlocal_intact = false;
};

// What the kernels need of it: the contact criterion and the crack-face law.
inline ContactLaw contact_law(const GrainBoundary& gb) {
  return {gb.tensile_strength, gb.cohesion, gb.friction_deg, gb.k_n, gb.k_s,
          gb.normal_contact == NormalContact::joint, gb.contact_stress == ContactStress::cell, gb.nonlocal_length,
          gb.nonlocal_tensile_only, gb.shear_tension_cutoff, gb.nonlocal_intact};
}
static_assert(GrainBoundary{}.tensile_strength == ContactLaw{}.tensile_strength &&
                  GrainBoundary{}.cohesion == ContactLaw{}.cohesion &&
                  GrainBoundary{}.friction_deg == ContactLaw{}.friction_deg && GrainBoundary{}.k_n == ContactLaw{}.k_n &&
                  GrainBoundary{}.k_s == ContactLaw{}.k_s && !ContactLaw{}.joint_normal,
              "an engine made without a case has the case's default boundary");

// How a bond cell's A and λ follow from E and μ (docs/model.md, "Elasticity"). paper: the
// paper's formulas as printed (the 3D isotropic average; on 2D triangles in plane strain they
// give a modulus 1.7–2.0 × E/(1−μ²)). continuum: A and λ such that the cell's rotation-averaged
// stiffness is the plane-strain continuum's of E and μ (bulk E/(2(1+μ)(1−2μ)), shear
// E/(2(1+μ))): E and μ are then the specimen's own Young's modulus and Poisson's ratio.
enum class Elasticity { paper, continuum };

// The microstructure: Voronoi grains of the listed minerals (host/grains/grains.hpp).
struct GrainSettings {
  double mean_size = 2.23e-3;     // D_g (m), mean equivalent-circle diameter
  unsigned seed = 1;
  double heterogeneity = 1.0;     // 0: jittered square grid … 1: Poisson-random seeds
  double aspect = 1.0;            // long/short axis
  double direction_deg = 90.0;    // long-axis direction from the x axis (90: vertical)
};

// uniaxial_compression, direct_tension: platens only. confined_compression: a confining pressure
// on the lateral faces, ramped first and then held while the top platen moves (plane strain,
// biaxial). sfut: the single face unloading test (docs/model.md, "Loading"; the paper's section 4).
enum class TestKind { uniaxial_compression, direct_tension, confined_compression, sfut };
const char* test_name(TestKind t);
enum class Platens { rough, smooth };  // rough: platen nodes held in x too; smooth: free to slide
// rest: F_d = −α|F| sign(v); platens: sign(v − v_ref) with v_ref the y velocity of the platens'
// homogeneous stretch (docs/model.md, "Damping").
enum class DampingReference { rest, platens };
// How confined compression reaches its confining pressure (loading.confining_stage).
enum class ConfiningStage { hydrostatic, lateral };
struct CaseSpec {
  std::string source_file;  // the case file as given
  std::string name;         // case name, used for out/<name>/

  // geometry: height H along y, thickness T along x (the paper's words), m
  double height = 0.1;
  double thickness = 0.05;

  // mesh
  double mesh_size = 2e-3;  // target element size (m)
  CellShape shape = CellShape::triangle;
  MeshAlgorithm mesh_algorithm = MeshAlgorithm::delaunay;  // gmsh's, for a meshed rectangle
  std::string mesh_file;    // a gmsh .msh to read instead of meshing; empty: mesh the rectangle
  double mesh_file_unit = 1e-3;  // metres per unit of the .msh coordinates

  Material material;               // the one material of a homogeneous case (no [[minerals]])
  Elasticity elasticity = Elasticity::paper;  // [model] elasticity: what E and μ mean

  // A grain case: minerals with their area fractions, grains and the grain boundary. Empty
  // `minerals` means homogeneous. The grain boundary's crack-face settings apply to every
  // ruptured bond of either kind of case.
  std::vector<Material> minerals;
  std::vector<double> mineral_fractions;
  GrainSettings grains;
  GrainBoundary grain_boundary;
  bool has_grains() const { return !minerals.empty(); }

  // loading
  TestKind test = TestKind::uniaxial_compression;
  double platen_velocity = 0.05;  // m/s, magnitude; the top platen moves, the bottom is held
  double ramp_time = 0.0;         // s, the platen velocity rises linearly over this time
  // The approach (ours; docs/model.md, "Loading"): with approach_velocity > 0 the platen moves at
  // it until the axial stress first reaches approach_stress, then slows linearly to
  // platen_velocity over ramp_time. The elastic stage below the first crack holds the same state
  // at either speed; what cracks sees only platen_velocity. 0: platen_velocity throughout.
  double approach_velocity = 0.0; // m/s, magnitude
  double approach_stress = 0.0;   // Pa, the axial (platen) stress at which the platen slows
  Platens platens = Platens::rough;
  double damping = 0.7;           // local damping coefficient α
  DampingReference damping_reference = DampingReference::rest;
  // confined_compression: σ3 on the left and right faces, ramped linearly over
  // confining_ramp_time with the platens at rest, then held for confining_hold_time before
  // the top platen starts to move. ConfiningStage::hydrostatic (the lab's triaxial procedure)
  // puts σ3 on the top face too, which the top platen then leaves free in y, so the specimen
  // reaches σ1 = σ3 before the platen loads it; lateral: the platen holds the top face during
  // the stage (the axial stress then only Poisson's share of σ3, the lateral faces loaded past it).
  ConfiningStage confining_stage = ConfiningStage::hydrostatic;
  double confining_pressure = 0.0;     // Pa
  double confining_ramp_time = 1e-3;   // s
  double confining_hold_time = 5e-4;   // s

  // sfut: left and right faces held in x, bottom platen in y, top platen moving down; at
  // release_fraction of the reference UCS the right face is released at once; the run goes
  // on until failure (stop_post_peak_fraction) and then for after_failure_time.
  struct Sfut {
    double release_fraction = 0.8;
    double reference_ucs = 0.0;        // Pa; from reference_ucs_MPa or reference_summary
    std::string reference_summary;     // a UCS run's summary.json the reference came from
    double damping_after_release = 0.05;  // local damping α after the release (dynamic phase)
    double release_speed = 0.0;        // m/s the face's support retreats at (a wall that only pushes); 0: at once
    double after_failure_time = 2e-3;  // s the fragments fly after failure
    double ejection_speed = 1.0;       // m/s out of the free face: a detached fragment is ejected
  } sfut;

  // end criteria (the run stops at the first one met)
  double stop_post_peak_fraction = 0.3;  // stress fell below this fraction of the peak, after it
  double stop_strain = 0.02;             // axial strain limit
  double stop_time = 1.0;                // s
  long long stop_steps = 100000000;      // step limit

  // solver
  double safety_factor = 0.9;  // dt = s · 2/ω_max (Gershgorin)
  double dt = 0.0;             // s; > 0: a hand-set step that replaces the bound
  Precision precision = Precision::f64;

  // output
  long long sample_every = 200;  // steps between samples (time series rows, guard checks)
  bool progress = true;          // a progress line on the terminal
  long long snapshot_every_steps = 0;  // snapshots.h5 at this step interval (0: none)
  double snapshot_every_strain = 0.0;  // ... and at this axial strain interval (0: none)
  double snapshot_every_time = 0.0;    // ... and at this simulated-time interval (s; 0: none)
  bool snapshot_events = true;         // snapshots at the events: peak, release, failure, end
  bool pictures = true;                // failure-pattern PNGs at the events
  long long checkpoint_every_steps = 0;  // checkpoint.h5 at this step interval (0: none)

  std::string resolved_toml;  // the resolved case as TOML text (what `gbdvib check` prints)
  std::string resolved_json;  // the same as JSON (what summary.json embeds)
};

}  // namespace gbdvib
