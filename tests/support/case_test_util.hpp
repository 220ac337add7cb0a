// Shared by the case-file tests: parse a case text, collect its error lines, compare
// materials and whole resolved cases.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using gbdvib::CaseError;
using gbdvib::CaseSpec;
using gbdvib::parse_case;

namespace {

const std::string kFile = "cases/x.toml";

// A fresh folder for the mesh files the tests write, made once per test program and removed
// at its exit.
inline const fs::path& temp_dir() { return gbdvib::testing::program_temp_dir("gbdvib_case_file_"); }

// A gmsh .msh (format 2.2) of a width x height rectangle in two triangles, in the file's units.
inline void write_rectangle_msh(const fs::path& p, double width, double height) {
  gbdvib::testing::write(p, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 " + std::to_string(width) +
                                " 0 0\n3 " + std::to_string(width) + " " + std::to_string(height) + " 0\n4 0 " +
                                std::to_string(height) + " 0\n$EndNodes\n$Elements\n2\n1 2 2 0 1 1 2 3\n"
                                "2 2 2 0 1 1 3 4\n$EndElements\n");
}

inline CaseSpec parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  return parse_case(text, kFile, sets, temp_dir().string());
}

// The error lines of a case that must fail.
inline std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse(text, sets);
  } catch (const CaseError& e) {
    return e.lines;
  }
  ADD_FAILURE() << "no CaseError for:\n" << text;
  return {};
}

// The case fails with exactly one line, and that line holds every one of `parts`.
inline void expect_one(const std::string& text, const std::vector<std::string>& parts,
                const std::vector<std::string>& sets = {}) {
  const auto lines = errors_of(text, sets);
  ASSERT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  for (const auto& p : parts)
    EXPECT_NE(lines[0].find(p), std::string::npos) << "'" << p << "' not in: " << lines[0];
}

// The fields of a Material / GrainBoundary: equal to the bit (a round trip), or within 4 ulps
// (values from the paper, converted to SI).
inline void expect_same_double(double a, double b, bool exact, const char* what) {
  if (exact) EXPECT_EQ(a, b) << what;
  else EXPECT_DOUBLE_EQ(a, b) << what;
}

inline void expect_material(const gbdvib::Material& a, const gbdvib::Material& b, bool exact = false) {
  EXPECT_EQ(a.name, b.name);
  expect_same_double(a.E, b.E, exact, "E");
  expect_same_double(a.mu, b.mu, exact, "mu");
  expect_same_double(a.rho, b.rho, exact, "rho");
  expect_same_double(a.eps_r, b.eps_r, exact, "eps_r");
  expect_same_double(a.eps_theta, b.eps_theta, exact, "eps_theta");
}

inline void expect_grain_boundary(const gbdvib::GrainBoundary& a, const gbdvib::GrainBoundary& b,
                           bool exact = false) {
  expect_same_double(a.E, b.E, exact, "E_gb");
  expect_same_double(a.mu, b.mu, exact, "mu_gb");
  expect_same_double(a.tensile_strength, b.tensile_strength, exact, "tensile_strength");
  expect_same_double(a.cohesion, b.cohesion, exact, "cohesion");
  expect_same_double(a.friction_deg, b.friction_deg, exact, "friction_deg");
  expect_same_double(a.k_n, b.k_n, exact, "k_n");
  expect_same_double(a.k_s, b.k_s, exact, "k_s");
  EXPECT_EQ(a.normal_contact, b.normal_contact);
  EXPECT_EQ(a.contact_area, b.contact_area);
  EXPECT_EQ(a.contact_stress, b.contact_stress);
  EXPECT_EQ(a.stiffness, b.stiffness);
  expect_same_double(a.width, b.width, exact, "width");
}


inline void expect_same(const CaseSpec& a, const CaseSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.thickness, b.thickness);
  EXPECT_EQ(a.mesh_size, b.mesh_size);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.mesh_file, b.mesh_file);
  EXPECT_EQ(a.mesh_file_unit, b.mesh_file_unit);
  expect_material(a.material, b.material, true);
  ASSERT_EQ(a.minerals.size(), b.minerals.size());
  for (std::size_t i = 0; i < a.minerals.size(); ++i)
    expect_material(a.minerals[i], b.minerals[i], true);
  EXPECT_EQ(a.mineral_fractions, b.mineral_fractions);
  EXPECT_EQ(a.grains.mean_size, b.grains.mean_size);
  EXPECT_EQ(a.grains.seed, b.grains.seed);
  EXPECT_EQ(a.grains.heterogeneity, b.grains.heterogeneity);
  EXPECT_EQ(a.grains.aspect, b.grains.aspect);
  EXPECT_EQ(a.grains.direction_deg, b.grains.direction_deg);
  expect_grain_boundary(a.grain_boundary, b.grain_boundary, true);
  EXPECT_EQ(a.test, b.test);
  EXPECT_EQ(a.platen_velocity, b.platen_velocity);
  EXPECT_EQ(a.ramp_time, b.ramp_time);
  EXPECT_EQ(a.platens, b.platens);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.stop_post_peak_fraction, b.stop_post_peak_fraction);
  EXPECT_EQ(a.stop_strain, b.stop_strain);
  EXPECT_EQ(a.stop_time, b.stop_time);
  EXPECT_EQ(a.stop_steps, b.stop_steps);
  EXPECT_EQ(a.safety_factor, b.safety_factor);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.precision, b.precision);
  EXPECT_EQ(a.sample_every, b.sample_every);
  EXPECT_EQ(a.progress, b.progress);
  EXPECT_EQ(a.resolved_toml, b.resolved_toml);
  EXPECT_EQ(a.resolved_json, b.resolved_json);
}

}  // namespace
