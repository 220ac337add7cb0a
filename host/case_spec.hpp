// The resolved case: every setting of a run in SI units, after the case file and the
// command line overrides were read and validated (host/case_file.cpp).
#pragma once
#include <string>
#include <vector>

#include "mesh.hpp"

namespace gbdvib {

// One mineral (or the single material of a homogeneous case). SI units.
struct Material {
  std::string name = "feldspar";
  double E = 8.45e9;          // Young's modulus (Pa)
  double mu = 0.2;            // Poisson's ratio μ
  double rho = 2600.0;        // density (kg/m³)
  double eps_r = 3.6e-3;      // critical bond strain ε_r
  double eps_theta = 3.06e-3; // critical bond-angle strain ε_θ (rad)
};

enum class TestKind { uniaxial_compression, direct_tension };
enum class Platens { rough, smooth };  // rough: platen nodes held in x too; smooth: free to slide
enum class Precision { f64, f32 };

struct CaseSpec {
  std::string source_file;  // the case file as given
  std::string name;         // case name, used for out/<name>/

  // geometry: height H along y, thickness T along x (the paper's words), m
  double height = 0.1;
  double thickness = 0.05;

  // mesh
  double mesh_size = 2e-3;  // target element size (m)
  CellShape shape = CellShape::triangle;
  std::string mesh_file;    // a gmsh .msh to read instead of meshing; empty: mesh the rectangle
  double mesh_file_unit = 1e-3;  // metres per unit of the .msh coordinates

  Material material;

  // loading
  TestKind test = TestKind::uniaxial_compression;
  double platen_velocity = 0.05;  // m/s, magnitude; the top platen moves, the bottom is held
  double ramp_time = 0.0;         // s, the platen velocity rises linearly over this time
  Platens platens = Platens::rough;
  double damping = 0.7;           // local damping coefficient α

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

  std::string resolved_toml;  // the resolved case as TOML text (what `gbdvib check` prints)
  std::string resolved_json;  // the same as JSON (what summary.json embeds)
};

}  // namespace gbdvib
