# The host's layers, one static library each, from the bottom up (docs/architecture.md, "Layers").
# A layer names only the layers below it (LAYERS, linked PUBLIC: their headers are part of its
# own); what it may include is that and what those reach, no more. tests/check_layers.py checks the
# #include lines of host/ against the table gbdvib_layer writes (host_layers.txt in the build tree),
# so an include in the wrong direction fails the test suite as well as, for a call, the link.
set(gbdvib_layers_table "")
function(gbdvib_layer name)
  cmake_parse_arguments(L "" "" "LAYERS;SOURCES" ${ARGN})
  add_library(gbdvib_${name} STATIC ${L_SOURCES})
  target_link_libraries(gbdvib_${name} PUBLIC gbdvib_host_externals)
  foreach(layer IN LISTS L_LAYERS)
    target_link_libraries(gbdvib_${name} PUBLIC gbdvib_${layer})
  endforeach()
  list(JOIN L_LAYERS " " below)
  set(gbdvib_layers_table "${gbdvib_layers_table}${name}:${below}\n" PARENT_SCOPE)
endfunction()

# gmsh: meshing a rectangle, reading a .msh.
gbdvib_layer(mesh SOURCES
  mesh/mesh.cpp
  mesh/mesh_order.cpp
)
# The grains' Voronoi tessellation (CGAL) and its statistics.
gbdvib_layer(grains SOURCES
  grains/grains.cpp
  grains/grain_stats.cpp
)
# Case files (the spec, the keys, includes, warnings), config and text files, atomic writes, digests.
# A case with mesh.file reads the mesh for the specimen's size: it stands on the mesh.
gbdvib_layer(case LAYERS mesh SOURCES
  case/case_file.cpp
  case/case_include.cpp
  case/case_keys.cpp
  case/case_warnings.cpp
  case/config_file.cpp
  case/atomic_file.cpp
  case/digest.cpp
  case/text_file.cpp
)
# The model the kernels run: bond cells, grains and grain boundaries, the stable step, cell energies.
gbdvib_layer(model LAYERS case grains SOURCES
  model/model_build.cpp
  model/grain_model.cpp
  model/stable_dt.cpp
  model/cell_energy.cpp
)
# Fragments and their energy, crack classes, the Hoek–Brown fit, the modulus.
gbdvib_layer(analysis LAYERS model SOURCES
  analysis/fragments.cpp
  analysis/crater.cpp
  analysis/fragment_energy.cpp
  analysis/failure_band.cpp
  analysis/hoek_brown.cpp
  analysis/modulus.cpp
)
# Files: snapshots (HDF5) and their XDMF, the state file, grains.h5 and the grain sizes.
gbdvib_layer(io LAYERS analysis SOURCES
  io/snapshots.cpp
  io/xdmf_writer.cpp
  io/state_file.cpp
  io/grains_output.cpp
  io/grain_sizes.cpp
)
# Pictures (Cairo): the failure picture and frames, the grains picture, legends and insets.
gbdvib_layer(pictures LAYERS io SOURCES
  pictures/picture.cpp
  pictures/picture_fields.cpp
  pictures/picture_legend.cpp
  pictures/picture_inset.cpp
  pictures/failure_picture.cpp
  pictures/failure_scene.cpp
  pictures/fragment_marks.cpp
  pictures/grains_picture.cpp
)
# One run: protocols, the time loop, checkpoints, signals, progress, the run folder and its output.
gbdvib_layer(run LAYERS pictures SOURCES
  run/protocol.cpp
  run/run.cpp
  run/phases.cpp
  run/end_criteria.cpp
  run/output_schedule.cpp
  run/run_finish.cpp
  run/energy_guard.cpp
  run/checkpoint.cpp
  run/interrupt.cpp
  run/progress.cpp
  run/run_figures.cpp
  run/run_output.cpp
  run/run_folder.cpp
)
# Studies: many runs from one study file, their tables and the Hoek–Brown fit.
gbdvib_layer(study LAYERS run SOURCES
  study/study_file.cpp
  study/study_plan.cpp
  study/study_row.cpp
  study/study_runner.cpp
  study/study_tables.cpp
  study/study_hoek_brown.cpp
)
# Calibration (NLopt): material parameters fitted to lab results through runs.
gbdvib_layer(calibrate LAYERS study SOURCES
  calibrate/calibrate.cpp
  calibrate/calibrate_file.cpp
  calibrate/calibrate_output.cpp
  calibrate/calibrate_runner.cpp
  calibrate/linear_step.cpp
)
# The commands (main.cpp, the gbdvib executable, is built in the top CMakeLists.txt).
gbdvib_layer(cli LAYERS calibrate SOURCES
  cli/cmd_pictures.cpp
  cli/cmd_grains.cpp
  cli/cmd_study.cpp
  cli/cmd_calibrate.cpp
  cli/openmp_env.cpp
)

file(WRITE ${CMAKE_BINARY_DIR}/host_layers.txt "${gbdvib_layers_table}")
