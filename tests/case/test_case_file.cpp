// The case-file reader: one test per kind of bad input (each must give exactly one error line
// that names the file or --set, the key, the value and what is allowed), then the good paths.
#include "host/case/case_file.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "tests/support/case_test_util.hpp"

// ---- shape and type ----

TEST(CaseFileBad, EmptyFileIsNotAllDefaults) {
  // Empty, blank, or comments only: refused, naming the file, even with --set options.
  const std::string path = (temp_dir() / "empty.toml").string();
  for (const char* text : {"", "\n  \n", "# a case\n# to come\n"}) {
    std::ofstream(path) << text;
    for (const std::vector<std::string>& sets : {std::vector<std::string>{}, {"stop.steps=10"}}) {
      try {
        gbdvib::load_case(path, sets);
        ADD_FAILURE() << "an empty case file was taken: '" << text << "'";
      } catch (const CaseError& e) {
        ASSERT_EQ(e.lines.size(), 1u);
        EXPECT_EQ(e.lines[0].find(path + ": the case file sets no keys (it is empty, or comments only)"), 0u)
            << e.lines[0];
      }
    }
  }
  std::ofstream(path) << "# a case\n[stop]\nsteps = 10\n";  // one key: a case
  EXPECT_EQ(gbdvib::load_case(path).stop_steps, 10);
}

TEST(CaseFileBad, UnknownSection) {
  expect_one("[geometri]\nheight_mm = 1\n",
             {kFile + ": geometri: unknown section", "case, geometry, mesh, material"});
}
TEST(CaseFileBad, UnknownKey) {
  expect_one("[mesh]\nelemnt = \"quad\"\n",
             {kFile + ": mesh.elemnt: unknown key; allowed in [mesh]: size_mm, element, algorithm, file, "
                      "file_unit_m"});
}
TEST(CaseFileBad, SectionNotATable) {
  expect_one("mesh = 3\n", {kFile + ": mesh = 3: must be a table"});
}
TEST(CaseFileBad, StringForNumber) {
  expect_one("[geometry]\nheight_mm = \"abc\"\n",
             {kFile + ": geometry.height_mm = \"abc\": must be a number (mm)"});
}
TEST(CaseFileBad, NumberForString) {
  expect_one("[material]\nname = 5\n", {kFile + ": material.name = 5: must be a string"});
}
TEST(CaseFileBad, FloatForIntegerSteps) {
  expect_one("[stop]\nsteps = 1.5\n", {kFile + ": stop.steps = 1.5: must be an integer >= 1"});
}
TEST(CaseFileBad, NonBoolProgress) {
  expect_one("[output]\nprogress = \"yes\"\n",
             {kFile + ": output.progress = \"yes\": must be true or false"});
}
TEST(CaseFileBad, NonFiniteNumber) {
  expect_one("[geometry]\nheight_mm = inf\n", {kFile + ": geometry.height_mm = inf: must be > 0"});
}
TEST(CaseFileBad, BadCaseName) {
  expect_one("[case]\nname = \"a b\"\n", {kFile + ": case.name = \"a b\": must match [A-Za-z0-9_.-]+"});
}

// ---- out of range: the value as written (1e-3 stays 1e-3) and the allowed range ----

TEST(CaseFileBad, EZero) {
  expect_one("[material]\nE_GPa = 0\n", {kFile + ": material.E_GPa = 0: must be > 0 (GPa)"});
}
TEST(CaseFileBad, MuHalf) {
  expect_one("[material]\nmu = 0.5\n", {kFile + ": material.mu = 0.5: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, MuMinusOne) {
  expect_one("[material]\nmu = -1\n", {kFile + ": material.mu = -1: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, MuPointSeven) {
  expect_one("[material]\nmu = 0.7\n", {kFile + ": material.mu = 0.7: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, DensityZero) {
  expect_one("[material]\ndensity_kg_m3 = 0.0\n",
             {kFile + ": material.density_kg_m3 = 0.0: must be > 0 (kg/m^3)"});
}
TEST(CaseFileBad, EpsRZero) {
  expect_one("[material]\neps_r = 0\n", {kFile + ": material.eps_r = 0: must be in (0, 1)"});
}
TEST(CaseFileBad, EpsThetaNegative) {
  expect_one("[material]\neps_theta = -1e-3\n",
             {kFile + ": material.eps_theta = -1e-3: must be in (0, 1) (rad)"});
}
TEST(CaseFileBad, SizeZero) {
  expect_one("[mesh]\nsize_mm = 0\n", {kFile + ": mesh.size_mm = 0: must be > 0 (mm)"});
}
TEST(CaseFileBad, SizeTooLarge) {
  expect_one("[mesh]\nsize_mm = 13\n",
             {kFile + ": mesh.size_mm = 13: must be > 0 and <= min(height_mm, thickness_mm)/4 = 12.5"});
}
TEST(CaseFileBad, DefaultSizeTooLargeForSmallSpecimen) {
  expect_one("[geometry]\nheight_mm = 4\n",
             {kFile + ": mesh.size_mm = 2.0 (the default): must be > 0 and <= ", "= 1 (mm)"});
}
TEST(CaseFileBad, HeightZero) {
  expect_one("[geometry]\nheight_mm = 0\n", {kFile + ": geometry.height_mm = 0: must be > 0 (mm)"});
}
TEST(CaseFileBad, ThicknessNegative) {
  expect_one("[geometry]\nthickness_mm = -50\n",
             {kFile + ": geometry.thickness_mm = -50: must be > 0 (mm)"});
}
TEST(CaseFileBad, DampingOne) {
  expect_one("[loading]\ndamping = 1\n", {kFile + ": loading.damping = 1: must be in [0, 1)"});
}
TEST(CaseFileBad, DampingNegative) {
  expect_one("[loading]\ndamping = -0.1\n", {kFile + ": loading.damping = -0.1: must be in [0, 1)"});
}
TEST(CaseFileBad, SafetyFactorZero) {
  expect_one("[solver]\nsafety_factor = 0\n",
             {kFile + ": solver.safety_factor = 0: must be in (0, 2]"});
}
TEST(CaseFileBad, SafetyFactorAboveTwo) {
  expect_one("[solver]\nsafety_factor = 2.5\n",
             {kFile + ": solver.safety_factor = 2.5: must be in (0, 2]"});
}
TEST(CaseFileBad, DtNegative) {
  expect_one("[solver]\ndt_s = -1e-9\n", {kFile + ": solver.dt_s = -1e-9: must be >= 0 (s"});
  expect_one("[sfut]\nrelease_speed_m_s = -0.1\n",
             {kFile + ": sfut.release_speed_m_s = -0.1: must be in [0, 10] (m/s; 0: the face is freed at once"});
}
TEST(CaseFileBad, SampleEveryZero) {
  expect_one("[output]\nsample_every = 0\n",
             {kFile + ": output.sample_every = 0: must be an integer >= 1"});
}
TEST(CaseFileBad, PlatenVelocityZero) {
  expect_one("[loading]\nplaten_velocity_m_s = 0\n",
             {kFile + ": loading.platen_velocity_m_s = 0: must be in (0, 10] (m/s)"});
}
TEST(CaseFileBad, PostPeakFractionOne) {
  expect_one("[stop]\npost_peak_fraction = 1\n",
             {kFile + ": stop.post_peak_fraction = 1: must be in [0, 1)"});
}
TEST(CaseFileBad, StrainZero) {
  expect_one("[stop]\nstrain = 0\n", {kFile + ": stop.strain = 0: must be in (0, 1)"});
}
TEST(CaseFileBad, StepsZero) {
  expect_one("[stop]\nsteps = 0\n", {kFile + ": stop.steps = 0: must be an integer >= 1"});
}

// ---- enumerations ----

TEST(CaseFileBad, TestKind) {
  expect_one("[loading]\ntest = \"shear\"\n",
             {kFile + ": loading.test = \"shear\": must be one of \"uniaxial_compression\", "
                      "\"direct_tension\""});
}
TEST(CaseFileBad, Element) {
  expect_one("[mesh]\nelement = \"hexagon\"\n",
             {kFile + ": mesh.element = \"hexagon\": must be one of \"triangle\", \"quad\""});
  expect_one("[mesh]\nalgorithm = \"advancing\"\n",
             {kFile + ": mesh.algorithm = \"advancing\": must be one of \"delaunay\", \"frontal\""});
}
TEST(CaseFileBad, Platens) {
  expect_one("[loading]\nplatens = \"sticky\"\n",
             {kFile + ": loading.platens = \"sticky\": must be one of \"rough\", \"smooth\""});
  expect_one("[loading]\ndamping_reference = \"ground\"\n",
             {kFile + ": loading.damping_reference = \"ground\": must be one of \"rest\", \"platens\""});
  expect_one("[loading]\nconfining_stage = \"isotropic\"\n",
             {kFile + ": loading.confining_stage = \"isotropic\": must be one of \"hydrostatic\", \"lateral\""});
}
TEST(CaseFileBad, NonlocalLength) {
  expect_one("[grain_boundary]\nnonlocal_length_mm = 2.0\n",
             {kFile + ": grain_boundary.nonlocal_length_mm = 2.0: must be 0 unless grain_boundary.contact_stress = "
                      "\"cell\" (it averages the cell reading's stress)"});
  expect_one("[grain_boundary]\ncontact_stress = \"cell\"\nnonlocal_length_mm = -1.0\n",
             {kFile + ": grain_boundary.nonlocal_length_mm = -1.0: must be >= 0 (mm)"});
  expect_one("[grain_boundary]\ncontact_stress = \"cell\"\nnonlocal_criteria = \"tensile\"\n",
             {kFile + ": grain_boundary.nonlocal_criteria = \"tensile\": \"tensile\" needs "
                      "grain_boundary.nonlocal_length_mm > 0 (it says which criteria read the nonlocal average)"});
  expect_one("[grain_boundary]\ncontact_stress = \"cell\"\nnonlocal_length_mm = 1.0\nnonlocal_criteria = \"shear\"\n",
             {kFile + ": grain_boundary.nonlocal_criteria = \"shear\": must be one of \"both\", \"tensile\""});
  expect_one("[grain_boundary]\ncontact_stress = \"cell\"\nnonlocal_length_mm = 1.0\nshear_tension_cutoff = true\n",
             {kFile + ": grain_boundary.shear_tension_cutoff = true: true needs grain_boundary.nonlocal_criteria = "
                      "\"tensile\" (where both criteria read one stress the tensile criterion already cuts the "
                      "shear envelope off at the tensile strength)"});
  expect_one("[grain_boundary]\nshear_tension_cutoff = 1\n",
             {kFile + ": grain_boundary.shear_tension_cutoff = 1: must be true or false"});
  expect_one("[grain_boundary]\nnonlocal_average = \"intact\"\n",
             {kFile + ": grain_boundary.nonlocal_average = \"intact\": \"intact\" needs "
                      "grain_boundary.nonlocal_length_mm > 0 (it says which neighbours the nonlocal average reads)"});
  expect_one("[grain_boundary]\ncontact_stress = \"cell\"\nnonlocal_length_mm = 1.0\nnonlocal_average = \"broken\"\n",
             {kFile + ": grain_boundary.nonlocal_average = \"broken\": must be one of \"all\", \"intact\""});
}
TEST(CaseFileBad, Precision) {
  expect_one("[solver]\nprecision = \"half\"\n",
             {kFile + ": solver.precision = \"half\": must be one of \"double\", \"float\""});
}

// ---- files ----

TEST(CaseFileBad, MissingMeshFile) {
  expect_one("[mesh]\nfile = \"nope.msh\"\n",
             {kFile + ": mesh.file = \"nope.msh\": must be an existing gmsh .msh file",
              "not found: " + (temp_dir() / "nope.msh").string()});
}
TEST(CaseFileBad, TomlSyntaxError) {
  expect_one("[mesh]\nsize_mm = = 2\n", {kFile + ":2:", ": TOML syntax error: "});
}
TEST(CaseFileBad, UnreadableCaseFile) {
  const std::string path = (temp_dir() / "no_such_case.toml").string();
  try {
    gbdvib::load_case(path);
    FAIL() << "no CaseError";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.lines.size(), 1u) << e.what();
    EXPECT_EQ(e.lines[0], path + ": cannot read the case file: No such file or directory");
  }
}

// ---- --set ----

TEST(CaseFileBad, MalformedSetNoEquals) {
  expect_one("", {"--set mesh.size_mm: malformed override; expected section.key=value"},
             {"mesh.size_mm"});
}
TEST(CaseFileBad, MalformedSetNoSection) {
  expect_one("", {"--set size_mm=0.25: malformed override"}, {"size_mm=0.25"});
}
TEST(CaseFileBad, SetUnknownKey) {
  expect_one("", {"--set mesh.elemnt=quad: mesh.elemnt: unknown key; allowed in [mesh]: size_mm"},
             {"mesh.elemnt=quad"});
}
TEST(CaseFileBad, SetUnknownSection) {
  expect_one("", {"--set meshes.size_mm=1: meshes: unknown section; allowed sections: case"},
             {"meshes.size_mm=1"});
}
TEST(CaseFileBad, SetBadValue) {
  expect_one("[material]\nmu = 0.2\n",
             {"--set material.mu=0.7: material.mu = 0.7: must be in (-1, 0.5)"},
             {"material.mu=0.7"});
}


// ---- good paths ----

TEST(CaseFile, SeveralProblemsGiveOneLineEach) {
  const auto lines = errors_of(
      "[mesh]\nelemnt = \"quad\"\n[material]\nmu = 0.7\n[stop]\nsteps = 0\n[output]\n"
      "progress = \"yes\"\n",
      {"solver.safety_factor=3", "oops"});
  ASSERT_EQ(lines.size(), 6u) << ::testing::PrintToString(lines);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  for (const char* p : {"mesh.elemnt: unknown key", "material.mu = 0.7", "stop.steps = 0",
                        "output.progress = \"yes\"", "--set solver.safety_factor=3: solver",
                        "--set oops: malformed"})
    EXPECT_NE(all.find(p), std::string::npos) << p;
}

TEST(CaseFile, DefaultsAreTheCaseSpecDefaultsInSI) {
  const CaseSpec c = parse("");
  const CaseSpec d;
  EXPECT_EQ(c.source_file, kFile);
  EXPECT_EQ(c.name, "x");  // the file's stem
  EXPECT_DOUBLE_EQ(c.height, d.height);
  EXPECT_DOUBLE_EQ(c.thickness, d.thickness);
  EXPECT_DOUBLE_EQ(c.mesh_size, d.mesh_size);
  EXPECT_EQ(c.shape, d.shape);
  EXPECT_EQ(c.mesh_file, "");
  EXPECT_DOUBLE_EQ(c.mesh_file_unit, d.mesh_file_unit);
  expect_material(c.material, d.material);
  EXPECT_EQ(c.test, d.test);
  EXPECT_DOUBLE_EQ(c.platen_velocity, d.platen_velocity);
  EXPECT_DOUBLE_EQ(c.ramp_time, d.ramp_time);
  EXPECT_EQ(c.platens, d.platens);
  EXPECT_DOUBLE_EQ(c.damping, d.damping);
  EXPECT_EQ(c.damping_reference, d.damping_reference);
  EXPECT_EQ(c.confining_stage, d.confining_stage);
  EXPECT_DOUBLE_EQ(c.stop_post_peak_fraction, d.stop_post_peak_fraction);
  EXPECT_DOUBLE_EQ(c.stop_strain, d.stop_strain);
  EXPECT_DOUBLE_EQ(c.stop_time, d.stop_time);
  EXPECT_EQ(c.stop_steps, d.stop_steps);
  EXPECT_DOUBLE_EQ(c.safety_factor, d.safety_factor);
  EXPECT_DOUBLE_EQ(c.dt, d.dt);
  EXPECT_EQ(c.precision, d.precision);
  EXPECT_EQ(c.sample_every, d.sample_every);
  EXPECT_EQ(c.progress, d.progress);
  EXPECT_FALSE(c.has_grains());
  EXPECT_TRUE(c.mineral_fractions.empty());
  expect_grain_boundary(c.grain_boundary, d.grain_boundary);
}

TEST(CaseFile, ResolvedHasEveryKey) {
  const CaseSpec c = parse("");
  const toml::table t = toml::parse(c.resolved_toml);
  std::size_t n = 0;
  for (auto&& [section, keys] : t) n += keys.as_table()->size();
  EXPECT_EQ(n, 67u) << c.resolved_toml;  // [grain_boundary] and [sfut] too; no [grains] (homogeneous)
  EXPECT_EQ(t["grain_boundary"]["nonlocal_length_mm"].value<double>(), 0.0);  // each cell's own stress unless asked
  EXPECT_EQ(t["grain_boundary"]["nonlocal_criteria"].value<std::string>(), "both");
  EXPECT_EQ(t["grain_boundary"]["shear_tension_cutoff"].value<bool>(), false);
  EXPECT_EQ(t["grain_boundary"]["nonlocal_average"].value<std::string>(), "all");
  EXPECT_EQ(t["material"]["angle_friction"].value<double>(), 0.0);  // the paper's fixed ε_θ unless asked
  EXPECT_EQ(t["material"]["angle_confinement"].value<double>(), 0.0);  // nor grown by the confinement
  EXPECT_EQ(t["sfut"]["release_speed_m_s"].value<double>(), 0.0);    // the paper's sudden release
  EXPECT_EQ(t["loading"]["damping_reference"].value<std::string>(), "rest");  // the paper's local damping
  EXPECT_EQ(t["loading"]["approach_velocity_m_s"].value<double>(), 0.0);     // the loading speed throughout
  EXPECT_EQ(t["loading"]["confining_stage"].value<std::string>(), "hydrostatic");  // the lab's triaxial stage
  EXPECT_FALSE(t.contains("grains"));
  EXPECT_FALSE(t.contains("minerals"));
  EXPECT_EQ(t["grain_boundary"]["mu"].value<std::string>(), "mean");
  EXPECT_EQ(t["mesh"]["size_mm"].value<double>(), 2.0);
  EXPECT_EQ(t["stop"]["steps"].value<long long>(), 100000000);
  EXPECT_NE(c.resolved_json.find("\"E_GPa\": 8.45"), std::string::npos) << c.resolved_json;
  EXPECT_NE(c.resolved_json.find("\"progress\": true"), std::string::npos) << c.resolved_json;
}

TEST(CaseFile, UnitConversion) {
  const CaseSpec c = parse("[mesh]\nsize_mm = 0.25\n[material]\nE_GPa = 8.45\n[geometry]\n"
                           "height_mm = 100\nthickness_mm = 50\n");  // integers where floats go
  EXPECT_DOUBLE_EQ(c.mesh_size, 2.5e-4);
  EXPECT_DOUBLE_EQ(c.material.E, 8.45e9);
  EXPECT_DOUBLE_EQ(c.height, 0.1);
  EXPECT_DOUBLE_EQ(c.thickness, 0.05);
}

TEST(CaseFile, OverridesWinOverTheFile) {
  const CaseSpec c = parse("[mesh]\nsize_mm = 2.0\n[loading]\ntest = \"uniaxial_compression\"\n",
                           {"mesh.size_mm=0.25", "loading.test=direct_tension",
                            "solver.precision = \"float\"", "output.progress=false",
                            "case.name=run-2"});
  EXPECT_DOUBLE_EQ(c.mesh_size, 2.5e-4);
  EXPECT_EQ(c.test, gbdvib::TestKind::direct_tension);
  EXPECT_EQ(c.precision, gbdvib::Precision::f32);
  EXPECT_FALSE(c.progress);
  EXPECT_EQ(c.name, "run-2");
  EXPECT_NE(c.resolved_toml.find("size_mm = 0.25\n"), std::string::npos) << c.resolved_toml;
}


// With mesh.file the specimen's size is the mesh's: the strain's height, the grains' box.
TEST(CaseFile, MeshFileGivesTheSpecimenSize) {
  write_rectangle_msh(temp_dir() / "small.msh", 9.74, 19.48);
  const CaseSpec c = parse("[mesh]\nfile = \"small.msh\"\n");
  EXPECT_NEAR(c.height, 19.48e-3, 1e-12);
  EXPECT_NEAR(c.thickness, 9.74e-3, 1e-12);
  EXPECT_NE(c.resolved_toml.find("height_mm = 19.48"), std::string::npos) << c.resolved_toml;
  // The same size given (within the tolerance) is taken.
  EXPECT_NEAR(parse("[geometry]\nheight_mm = 19.5\n[mesh]\nfile = \"small.msh\"\n").height, 19.48e-3, 1e-12);
}

TEST(CaseFile, GeometryContradictingTheMeshFileIsRefused) {
  write_rectangle_msh(temp_dir() / "small.msh", 9.74, 19.48);
  const std::string mesh = (temp_dir() / "small.msh").string();
  const auto lines = errors_of("[geometry]\nheight_mm = 100\n[mesh]\nfile = \"small.msh\"\n", {});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find(kFile + ": geometry.height_mm = 100: contradicts mesh.file " + mesh), std::string::npos)
      << lines[0];
  EXPECT_NE(lines[0].find("the mesh is 9.74 mm wide, 19.48 mm high"), std::string::npos) << lines[0];
  // A --set is named as where the value came from; both keys are reported.
  const auto both = errors_of("[mesh]\nfile = \"small.msh\"\n", {"geometry.thickness_mm=50", "geometry.height_mm=100"});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_NE(both[0].find("geometry.height_mm = 100: contradicts"), std::string::npos) << both[0];
  EXPECT_NE(both[1].find("geometry.thickness_mm = 50: contradicts"), std::string::npos) << both[1];
  // The mesh's unit is part of its size: the same file read in metres is 1000 times larger.
  EXPECT_FALSE(errors_of("[mesh]\nfile = \"small.msh\"\nfile_unit_m = 1\n[geometry]\nheight_mm = 19.48\n", {}).empty());
}

TEST(CaseFile, ResolvedTomlRoundTrips) {
  write_rectangle_msh(temp_dir() / "quads.msh", 0.0405, 0.08);  // file_unit_m = 1
  const CaseSpec a = parse(
      "[case]\nname = \"rt\"\n[geometry]\nheight_mm = 80\nthickness_mm = 40.5\n"
      "[mesh]\nsize_mm = 0.3\nelement = \"quad\"\nfile = \"quads.msh\"\nfile_unit_m = 1\n"
      "[material]\nname = \"biotite \\\"dark\\\"\"\nE_GPa = 1e-1\nmu = 0.3\neps_theta = 0.1\n"
      "[loading]\ntest = \"direct_tension\"\nplatens = \"smooth\"\nramp_time_s = 1e-4\n"
      "damping_reference = \"platens\"\nconfining_stage = \"lateral\"\n"
      "[stop]\nsteps = 12345\n[solver]\ndt_s = 3.3e-9\nprecision = \"float\"\n"
      "[output]\nprogress = false\nsample_every = 7\n");
  EXPECT_EQ(a.mesh_file, (temp_dir() / "quads.msh").string());
  EXPECT_NO_THROW((void)toml::parse(a.resolved_toml)) << a.resolved_toml;
  // Read back from another folder: the mesh path was resolved to an absolute one.
  expect_same(a, parse_case(a.resolved_toml, kFile, {}, "/"));
}

TEST(CaseFile, ShippedCasesLoad) {
  const std::string dir = std::string(GBDVIB_SOURCE_DIR) + "/cases/";
  const CaseSpec u = gbdvib::load_case(dir + "ucs_homogeneous.toml");
  EXPECT_EQ(u.name, "ucs_homogeneous");
  EXPECT_EQ(u.test, gbdvib::TestKind::uniaxial_compression);
  EXPECT_DOUBLE_EQ(u.stop_post_peak_fraction, 0.5);
  EXPECT_DOUBLE_EQ(u.stop_strain, 0.02);
  EXPECT_DOUBLE_EQ(u.mesh_size, 2e-3);
  const CaseSpec t = gbdvib::load_case(dir + "tension_homogeneous.toml");
  EXPECT_EQ(t.name, "tension_homogeneous");
  EXPECT_EQ(t.test, gbdvib::TestKind::direct_tension);
  EXPECT_DOUBLE_EQ(t.stop_post_peak_fraction, 0.3);
  EXPECT_DOUBLE_EQ(t.stop_strain, 0.005);
  // The paper's resolution, as the case file's comment says.
  EXPECT_DOUBLE_EQ(gbdvib::load_case(dir + "ucs_homogeneous.toml", {"mesh.size_mm=0.25"}).mesh_size,
                   2.5e-4);
}

// ---- grain cases: good paths ----

// ---- the protocols' keys: confined compression and the SFUT ----

TEST(CaseFile, ConfiningPressureOnlyForConfinedCompression) {
  expect_one("[loading]\ntest = \"uniaxial_compression\"\nconfining_pressure_MPa = 10\n",
             {"loading.confining_pressure_MPa = 10", "confined_compression", "uniaxial_compression"});
  const CaseSpec c = parse("[loading]\ntest = \"confined_compression\"\nconfining_pressure_MPa = 10\n");
  EXPECT_EQ(c.test, gbdvib::TestKind::confined_compression);
  EXPECT_DOUBLE_EQ(c.confining_pressure, 10e6);
}

TEST(CaseFile, SfutNeedsItsReferenceUcs) {
  expect_one("[loading]\ntest = \"sfut\"\n", {"sfut.reference_ucs_MPa", "must be > 0", "reference_summary"});
  const CaseSpec c = parse("[loading]\ntest = \"sfut\"\n[sfut]\nreference_ucs_MPa = 150\n");
  EXPECT_DOUBLE_EQ(c.sfut.reference_ucs, 150e6);
  EXPECT_DOUBLE_EQ(c.sfut.release_fraction, 0.8);
  expect_one("[loading]\ntest = \"sfut\"\n[sfut]\nreference_ucs_MPa = 150\nreference_summary = \"x.json\"\n",
             {"sfut.reference_summary", "not both"});
}

// loading.approach_velocity_m_s and approach_stress_MPa go together, and the approach ends before
// the SFUT's release (80 % of 150 MPa here: 120 MPa).
TEST(CaseFile, TheApproachNeedsItsStressAndEndsBeforeTheRelease) {
  expect_one("[loading]\napproach_velocity_m_s = 0.2\n",
             {kFile + ": loading.approach_stress_MPa = 0.0 (the default): must be > 0 when loading.approach_velocity_m_s > 0"});
  expect_one("[loading]\napproach_stress_MPa = 50\n",
             {"loading.approach_stress_MPa = 50", "must be 0 unless loading.approach_velocity_m_s > 0"});
  expect_one("[loading]\ntest = \"sfut\"\napproach_velocity_m_s = 0.2\napproach_stress_MPa = 120\n[sfut]\n"
             "reference_ucs_MPa = 150\n",
             {"loading.approach_stress_MPa = 120", "must be below the SFUT's release stress", "= 120 MPa"});
  const CaseSpec c = parse("[loading]\ntest = \"sfut\"\napproach_velocity_m_s = 0.2\napproach_stress_MPa = 90\n"
                           "[sfut]\nreference_ucs_MPa = 150\n");
  EXPECT_DOUBLE_EQ(c.approach_velocity, 0.2);
  EXPECT_DOUBLE_EQ(c.approach_stress, 90e6);
  EXPECT_EQ(parse("").approach_velocity, 0.0);  // off unless asked
}

TEST(CaseFile, SfutReferenceFromAUcsSummary) {
  const fs::path good = temp_dir() / "ucs_summary.json";
  std::ofstream(good) << "{\n  \"status\": \"completed\",\n  \"peak_stress_MPa\": 123.5,\n}\n";
  const CaseSpec c = parse("[loading]\ntest = \"sfut\"\n[sfut]\nreference_summary = \"ucs_summary.json\"\n");
  EXPECT_DOUBLE_EQ(c.sfut.reference_ucs, 123.5e6);
  EXPECT_NE(c.resolved_toml.find(good.string()), std::string::npos) << "the resolved case names the file read";
  expect_one("[loading]\ntest = \"sfut\"\n[sfut]\nreference_summary = \"missing.json\"\n",
             {"sfut.reference_summary", "missing.json", "cannot read"});
  const fs::path empty = temp_dir() / "empty_summary.json";
  std::ofstream(empty) << "{\"status\": \"blow-up\"}\n";
  expect_one("[loading]\ntest = \"sfut\"\n[sfut]\nreference_summary = \"empty_summary.json\"\n",
             {"sfut.reference_summary", "no positive peak_stress_MPa"});
}
