include(GoogleTest)

add_library(phosphor_test_support STATIC support/chi_square.cpp support/sphere_chi_square.cpp)
target_include_directories(phosphor_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_test_support PUBLIC phosphor_warnings GTest::gtest glm::glm)

# Unit tests: deterministic checks against closed forms and fixtures.
add_executable(phosphor_unit_tests
  unit/bsdf_reciprocity_test.cpp
  unit/bsdf_sample_consistency_test.cpp
  unit/camera_matrices_test.cpp
  unit/camera_test.cpp
  unit/catalog_test.cpp
  unit/color_preview_test.cpp
  unit/colorimetry_test.cpp
  unit/dependencies_smoke_test.cpp
  unit/disk_warp_test.cpp
  unit/emission_scale_test.cpp
  unit/exr_layers_test.cpp
  unit/exr_output_test.cpp
  unit/exr_rgb_space_test.cpp
  unit/falsecolor_preview_test.cpp
  unit/grid_overlay_test.cpp
  unit/fresnel_test.cpp
  unit/ior_test.cpp
  unit/material_test.cpp
  unit/ocio_roles_test.cpp
  unit/microfacet_test.cpp
  unit/piecewise_quadratic_distribution_test.cpp
  unit/reradiation_matrix_test.cpp
  unit/stokes_emission_test.cpp
  unit/sampler_test.cpp
  unit/sensor_lane_weights_test.cpp
  unit/spectrum_table_lanes_test.cpp
  unit/shadow_ray_test.cpp
  unit/shape_builder_test.cpp
  unit/smooth_bsdf_test.cpp
  unit/spectrum_csv_test.cpp
  unit/spectrum_integral_test.cpp
  unit/spectrum_table_test.cpp
  unit/texture_test.cpp
)
target_link_libraries(phosphor_unit_tests PRIVATE phosphor_output phosphor_core phosphor_test_support
  GTest::gtest_main embree PkgConfig::OIIO PkgConfig::OCIO)
target_compile_definitions(phosphor_unit_tests PRIVATE
  PHOSPHOR_SOURCE_DATA_DIR="${PHOSPHOR_SOURCE_DATA_DIR}")
gtest_discover_tests(phosphor_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# The segment solver's four-wide vectors, compiled without AVX (GCC's ABI
# note), and without fused multiply-adds, as in the library.
set_source_files_properties(unit/piecewise_quadratic_distribution_test.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off")

# Unit tests of the scene reader and its spectral inputs (blackbody, RGB
# upsampling). A separate binary because it does not load Embree, OIIO or
# OCIO: each ctest entry starts in milliseconds instead of 0.15 s.
add_executable(phosphor_scene_tests
  unit/blackbody_test.cpp
  unit/hostile_input_test.cpp
  unit/irradiance_sensors_test.cpp
  unit/param_set_test.cpp
  unit/photometry_files_test.cpp
  unit/photometry_test.cpp
  unit/rgb_upsampling_test.cpp
  unit/scene_error_test.cpp
  unit/scene_format_doc_test.cpp
  unit/scene_parser_test.cpp
  unit/spectrum_value_test.cpp
  unit/srgb_basis_test.cpp
  unit/transform_value_test.cpp
)
target_link_libraries(phosphor_scene_tests PRIVATE phosphor_scene phosphor_test_support
  GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(phosphor_scene_tests PRIVATE
  PHOSPHOR_SOURCE_DATA_DIR="${PHOSPHOR_SOURCE_DATA_DIR}")
gtest_discover_tests(phosphor_scene_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Unit tests of the command-line program's own parts (tools/): output
# paths checked and committed, safe file names, temporary names; the error
# metrics of `phosphor compare`.
add_executable(phosphor_cli_tests unit/batch_swatches_test.cpp unit/command_line_test.cpp unit/image_metrics_test.cpp
  unit/output_paths_test.cpp)
target_link_libraries(phosphor_cli_tests PRIVATE phosphor_cli phosphor_test_support GTest::gtest_main
  nlohmann_json::nlohmann_json)
gtest_discover_tests(phosphor_cli_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Statistical tests: chi-square and z-tests with fixed seeds (support/).
add_executable(phosphor_stat_tests
  stat/bsdf_chi_square_test.cpp
  stat/bsdf_furnace_test.cpp
  stat/chi_square_test.cpp
  stat/cmis_distribution_test.cpp
  stat/ggx_visible_normal_test.cpp
  stat/light_sampling_test.cpp
  stat/sphere_chi_square_test.cpp
  stat/wavelength_distribution_test.cpp
)
target_link_libraries(phosphor_stat_tests PRIVATE phosphor_integrators phosphor_test_support
  GTest::gtest_main)
gtest_discover_tests(phosphor_stat_tests PROPERTIES LABELS stat DISCOVERY_TIMEOUT 60)

# Render tests: whole images against closed forms and each other (z-tests).
add_executable(phosphor_render_tests
  render/closed_form_render_test.cpp
  render/fluorescence_render_test.cpp
  render/reradiation_matrix_render_test.cpp
  render/irradiance_test.cpp
  render/light_groups_test.cpp
  render/render_passes_test.cpp
  render/reuse_test.cpp
  render/roulette_boost_test.cpp
  render/spectral_exr_test.cpp
)
target_include_directories(phosphor_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phosphor_render_tests PRIVATE phosphor_integrators phosphor_test_support
  GTest::gtest_main OpenEXR::OpenEXR)
gtest_discover_tests(phosphor_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The wavelength samplers against each other on every shipped scene: whole
# renders, z-tests and relMSE ratios, so labelled stat (the sanitizer run
# covers the same code through the render tests, faster).
add_executable(phosphor_sampler_comparison_tests render/wavelength_sampler_comparison_test.cpp)
target_include_directories(phosphor_sampler_comparison_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phosphor_sampler_comparison_tests PRIVATE phosphor_integrators phosphor_test_support
  GTest::gtest_main)
gtest_discover_tests(phosphor_sampler_comparison_tests PROPERTIES LABELS stat DISCOVERY_TIMEOUT 60)

# The command line, end to end: the README's first command at 1 spp, and a
# bad flag that must fail with a one-line error.
add_test(NAME cli.render_default_scene
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_default_scene.exr --spp 1 -q)
add_test(NAME cli.render_with_a_preview
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json --spp 1 -q --resolution 64 64
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_preview.exr --preview ${CMAKE_CURRENT_BINARY_DIR}/cli_preview.png)
add_test(NAME cli.render_with_a_falsecolor_preview
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json --spp 1 -q --resolution 64 64
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_falsecolor.exr --falsecolor ${CMAKE_CURRENT_BINARY_DIR}/cli_falsecolor.png
          --falsecolor-range 1:100000)
add_test(NAME cli.rejects_an_unknown_falsecolor_map_before_rendering
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json -o unused.exr
          --falsecolor unused.png --falsecolor-map jet)
set_tests_properties(cli.rejects_an_unknown_falsecolor_map_before_rendering PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown false colour map 'jet' \\(maps: turbo")
add_test(NAME cli.rejects_an_unknown_view_before_rendering
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json -o unused.png --view Filmic)
set_tests_properties(cli.rejects_an_unknown_view_before_rendering PROPERTIES
  PASS_REGULAR_EXPRESSION "has no view 'Filmic' \\(views: ")
add_test(NAME cli.info_writes_the_table_the_renderer_uses
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/info_write_csv_test.sh $<TARGET_FILE:phosphor>)
set_tests_properties(cli.info_writes_the_table_the_renderer_uses PROPERTIES LABELS render)
add_test(NAME cli.batch_whiteness_agrees_with_colour_science
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/whiteness_batch_test.sh $<TARGET_FILE:phosphor> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.batch_whiteness_agrees_with_colour_science PROPERTIES LABELS render TIMEOUT 300)
add_test(NAME cli.render_line_lamps
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/line-lamps.json
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_line_lamps.exr --spp 1 -q)
add_test(NAME cli.rejects_zero_spp
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json -o unused.exr --spp 0)
set_tests_properties(cli.rejects_zero_spp PROPERTIES
  PASS_REGULAR_EXPRESSION "phosphor: error: --spp must be at least 1, found 0")
add_test(NAME cli.rejects_an_unwritable_output_before_rendering
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json -o /nonexistent-folder/x.exr)
set_tests_properties(cli.rejects_an_unwritable_output_before_rendering PROPERTIES
  PASS_REGULAR_EXPRESSION "the folder /nonexistent-folder does not exist")
add_test(NAME cli.measure_the_office_desk
  COMMAND phosphor measure ${CMAKE_SOURCE_DIR}/data/scenes/office-desk.json --spp 16
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_office_desk.json)
set_tests_properties(cli.measure_the_office_desk PROPERTIES
  PASS_REGULAR_EXPRESSION "grid 'desk' \\(16x8\\): illuminance min [0-9.]+ avg [0-9.]+ max")
add_test(NAME cli.measure_rejects_a_scene_without_sensors
  COMMAND phosphor measure ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json -o unused.json)
set_tests_properties(cli.measure_rejects_a_scene_without_sensors PROPERTIES
  PASS_REGULAR_EXPRESSION "the scene has no \"sensors\" block")
# compare: two renders of the same size, then one with spectral bins too.
add_test(NAME cli.render_spectral_bins
  COMMAND phosphor render ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json --spp 1 -q --resolution 64 64
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli_spectral.exr --spectral-bins 4 --spectral-range 400:700)
set_tests_properties(cli.render_with_a_preview cli.render_with_a_falsecolor_preview cli.render_spectral_bins
  PROPERTIES FIXTURES_SETUP cli_renders)
add_test(NAME cli.compare_two_renders
  COMMAND phosphor compare ${CMAKE_CURRENT_BINARY_DIR}/cli_preview.exr ${CMAKE_CURRENT_BINARY_DIR}/cli_falsecolor.exr)
set_tests_properties(cli.compare_two_renders PROPERTIES FIXTURES_REQUIRED cli_renders
  PASS_REGULAR_EXPRESSION "mean CIEDE2000 [0-9.]+ \\(CIELAB against D65 white")
add_test(NAME cli.compare_rejects_different_channels
  COMMAND phosphor compare ${CMAKE_CURRENT_BINARY_DIR}/cli_spectral.exr ${CMAKE_CURRENT_BINARY_DIR}/cli_preview.exr)
set_tests_properties(cli.compare_rejects_different_channels PROPERTIES FIXTURES_REQUIRED cli_renders
  PASS_REGULAR_EXPRESSION "the images have different channels: .*cli_spectral.exr has S0.437,500000nm")
set_tests_properties(cli.render_default_scene cli.render_line_lamps cli.rejects_zero_spp
  cli.render_spectral_bins cli.compare_two_renders cli.compare_rejects_different_channels
  cli.measure_the_office_desk cli.measure_rejects_a_scene_without_sensors
  cli.render_with_a_preview cli.rejects_an_unknown_view_before_rendering
  cli.render_with_a_falsecolor_preview cli.rejects_an_unknown_falsecolor_map_before_rendering
  cli.rejects_an_unwritable_output_before_rendering PROPERTIES LABELS render)

# Counts allocations on the hot path (replaces global operator new, so it is
# a binary of its own).
add_executable(phosphor_hot_path_tests render/hot_path_allocation_test.cpp)
target_include_directories(phosphor_hot_path_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phosphor_hot_path_tests PRIVATE phosphor_integrators phosphor_test_support GTest::gtest_main)
gtest_discover_tests(phosphor_hot_path_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The benchmark's quick mode: its outputs exist and are finite (the numbers
# themselves are the README's, not a test's).
add_test(NAME bench.quick
  COMMAND ${CMAKE_SOURCE_DIR}/tools/bench.py --quick --phosphor $<TARGET_FILE:phosphor>
          --out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick --cache ${CMAKE_CURRENT_BINARY_DIR}/bench-cache)
# Embree's packet and stream queries answer as rtcIntersect1 does on the
# glossy box's wavefronts (the tool exits 2 otherwise); its timings are the
# README's.
add_test(NAME bench.ray_bench_methods_agree
  COMMAND phosphor_ray_bench ${CMAKE_SOURCE_DIR}/data/scenes/cornell-glossy.json --resolution 32 32 --spp 2 --repeat 1)
set_tests_properties(bench.ray_bench_methods_agree PROPERTIES LABELS bench)
add_test(NAME bench.wavelength_bench_lockstep_agrees
  COMMAND phosphor_wavelength_bench ${CMAKE_SOURCE_DIR}/data/scenes/line-lamps.json --tuples 20000 --repeat 1)
set_tests_properties(bench.wavelength_bench_lockstep_agrees PROPERTIES LABELS bench)
add_test(NAME bench.quick_outputs
  COMMAND ${CMAKE_SOURCE_DIR}/tools/check_bench_outputs.py ${CMAKE_CURRENT_BINARY_DIR}/bench-quick
          cornell-fl11 line-lamps)
set_tests_properties(bench.quick PROPERTIES FIXTURES_SETUP bench_quick)
set_tests_properties(bench.quick_outputs PROPERTIES FIXTURES_REQUIRED bench_quick)
set_tests_properties(bench.quick bench.quick_outputs PROPERTIES LABELS bench)

# Batches: a sweep interrupted and resumed equals one run straight through;
# manifest errors are one clear line.
add_test(NAME cli.batch_resumes_to_the_same_report
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/resume_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_CURRENT_SOURCE_DIR}/batch/small.json ${CMAKE_CURRENT_BINARY_DIR}/batch-resume)
foreach(bad unknown-key missing-spd empty-sweep unknown-parameter)
  add_test(NAME cli.batch_rejects_${bad}
    COMMAND phosphor batch ${CMAKE_CURRENT_SOURCE_DIR}/batch/bad-${bad}.json
            --output ${CMAKE_CURRENT_BINARY_DIR}/batch-bad)
  set_tests_properties(cli.batch_rejects_${bad} PROPERTIES LABELS render)
endforeach()
set_tests_properties(cli.batch_rejects_unknown-key PROPERTIES
  PASS_REGULAR_EXPRESSION "bad-unknown-key.json:1: unknown key 'sensor' in the top level")
set_tests_properties(cli.batch_rejects_missing-spd PROPERTIES
  PASS_REGULAR_EXPRESSION "job 1 \\(lamp = no-such-lamp.csv\\): .*no-such-lamp.csv: no such file")
set_tests_properties(cli.batch_rejects_empty-sweep PROPERTIES
  PASS_REGULAR_EXPRESSION "bad-empty-sweep.json:3: parameter 'lamp' has no values")
set_tests_properties(cli.batch_rejects_unknown-parameter PROPERTIES
  PASS_REGULAR_EXPRESSION "bad-unknown-parameter.json:2: the base scene has no 'shapes\\[7\\].emision.spectrum'")
add_test(NAME cli.merge_of_parts_equals_the_unsplit_render
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/merge_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data/scenes/office-desk.json ${CMAKE_CURRENT_BINARY_DIR}/merge-test)
add_test(NAME cli.resume_equals_the_uninterrupted_render
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/resume_render_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json ${CMAKE_CURRENT_BINARY_DIR}/resume-render)
set_tests_properties(cli.resume_equals_the_uninterrupted_render PROPERTIES LABELS render)
add_test(NAME cli.outputs_stay_under_the_output_and_existing_images_survive
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/output_safety_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/output-safety)
set_tests_properties(cli.outputs_stay_under_the_output_and_existing_images_survive PROPERTIES LABELS render)
set_tests_properties(cli.batch_resumes_to_the_same_report cli.merge_of_parts_equals_the_unsplit_render
  PROPERTIES LABELS render)

# Slurm for scale-out: a single-node Slurm started by tools/slurm_local.sh
# runs a four-task array (two jobs × two parts), then the report job merges.
add_test(NAME slurm.four_task_array_then_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_CURRENT_SOURCE_DIR}/batch/split.json ${CMAKE_CURRENT_BINARY_DIR}/slurm-test)
set_tests_properties(slurm.four_task_array_then_merge PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 400)

# The bad-input catalogue (tests/bad_inputs/cases.txt): one ctest per
# malformed input, through the real CLI (run_case.sh says what it asserts).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases.txt bad_input_cases)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS bad_inputs/cases.txt)  # new cases reconfigure
foreach(line IN LISTS bad_input_cases)
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  string(REPLACE " | " ";" fields "${line}")
  list(GET fields 0 name)
  list(GET fields 1 arguments)
  list(GET fields 2 expected)
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  add_test(NAME bad_input.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_case.sh $<TARGET_FILE:phosphor>
            ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs ${CMAKE_SOURCE_DIR}/data "${expected}" ${arguments})
  set_tests_properties(bad_input.${name} PROPERTIES LABELS unit TIMEOUT 60)  # a hang fails
endforeach()

# Numerical guards: 20 shipped scenes, hard cases among them, rendered with
# every integrator and wavelength sampler; no non-finite sample or pixel.
foreach(scene cornell-fl11 cornell-d65 cornell-led cornell-glossy line-lamps laser-plane prism-fl11
              lamp-beyond-sensor office-desk hard-narrow-line hard-dim-sensor hard-closed-box
              hard-bright-line-dim-lamp hard-grazing-light hard-tiny-light hard-light-in-glass
              hard-point-on-surface hard-high-ior hard-slivers hard-black-world brightener-uv)
  add_test(NAME guard.${scene}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/guard_test.sh $<TARGET_FILE:phosphor>
            ${CMAKE_SOURCE_DIR}/data/scenes/${scene}.json ${CMAKE_CURRENT_BINARY_DIR}/guard)
  set_tests_properties(guard.${scene} PROPERTIES LABELS render)
endforeach()

# Validation against an independent renderer, Mitsuba 3 (docs/validation-mitsuba.md):
# region means of the diffuse Cornell boxes (and of the closed box's direct
# lighting) agree within the Bonferroni-corrected z threshold, with enough
# samples that a 0.5 % bias would show. tools/setup_mitsuba.sh installs Mitsuba
# into BUILD_DIR/mitsuba-venv; without it the tests are SKIPPED. Not in the
# sanitizer build (the Python tool and the sampling budget gain nothing there).
if(NOT PHOSPHOR_SANITIZE)
  set(PHOSPHOR_MITSUBA_PYTHON "${CMAKE_BINARY_DIR}/mitsuba-venv/bin/python" CACHE FILEPATH
      "Python with mitsuba==3.9.1 for the validation.mitsuba tests")
  add_test(NAME validation.mitsuba
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/mitsuba_compare.sh ${PHOSPHOR_MITSUBA_PYTHON}
            ${CMAKE_SOURCE_DIR}/data/scenes/cornell-d65.json ${CMAKE_SOURCE_DIR}/data/scenes/cornell-fl11.json
            ${CMAKE_SOURCE_DIR}/data/scenes/cornell-led.json ${CMAKE_SOURCE_DIR}/data/scenes/cornell-two-lamps.json
            --phosphor $<TARGET_FILE:phosphor> --work ${CMAKE_CURRENT_BINARY_DIR}/validation-mitsuba)
  add_test(NAME validation.mitsuba_closed_box_direct
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/mitsuba_compare.sh ${PHOSPHOR_MITSUBA_PYTHON}
            ${CMAKE_SOURCE_DIR}/data/scenes/hard-closed-box.json --max-depth 1 --resolution 64 48
            --phosphor $<TARGET_FILE:phosphor> --work ${CMAKE_CURRENT_BINARY_DIR}/validation-mitsuba-closed-box)
  set_tests_properties(validation.mitsuba validation.mitsuba_closed_box_direct
    PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# Validation (label `validation`, README "Validation"): Phosphor's irradiance
# sensors against answers it did not compute (Lambert's polygon formula, the
# integrating sphere, a numerical integral of the rough-dielectric BTDF, the
# spot's closed form), and every technique, wavelength sampler and
# integrator against every other on the shipped scenes, with
# standard errors from independent runs (validation/seed_statistics.h).
add_executable(phosphor_validation_tests
  validation/area_light_validation_test.cpp
  validation/estimator_consistency_test.cpp
  validation/integrating_sphere_test.cpp
  validation/lambert_polygon.cpp
  validation/lambert_polygon_test.cpp
  validation/light_selection_test.cpp
  validation/rough_dielectric_reference.cpp
  validation/rough_dielectric_test.cpp
  validation/seed_statistics.cpp
  validation/seed_statistics_test.cpp
  validation/sensor_error_coverage_test.cpp
  validation/luminaire_test.cpp
  validation/spot_light_test.cpp
)
target_include_directories(phosphor_validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phosphor_validation_tests PRIVATE phosphor_integrators phosphor_test_support
  GTest::gtest_main fmt::fmt)
target_compile_definitions(phosphor_validation_tests PRIVATE
  PHOSPHOR_SOURCE_DATA_DIR="${PHOSPHOR_SOURCE_DATA_DIR}")
gtest_discover_tests(phosphor_validation_tests PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

# Hostile inputs (issue 15) that take several steps: FIFOs, and edits
# between a render and its resume, merge or batch rerun.
add_test(NAME cli.edited_inputs_are_noticed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/input_change_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/input-change)
set_tests_properties(cli.edited_inputs_are_noticed PROPERTIES LABELS render TIMEOUT 300)

# The layers and folders of docs/architecture.md, read from the includes: no
# file includes a layer above its own, and no folder includes another in a
# circle (tools/check_includes.py).
add_test(NAME layers.includes_point_down COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/check_includes.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layers.includes_point_down PROPERTIES LABELS unit)

# Phosphor's EXR through OpenEXR's own utilities (Debian openexr): exr2aces
# keeps the colour (issue 17: a lone Y channel made RgbaInputFile read the
# file as luminance). Skipped without the utilities.
add_test(NAME cli.openexr_tools_read_the_colour
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/openexr_tools_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/openexr-tools)
set_tests_properties(cli.openexr_tools_read_the_colour PROPERTIES LABELS render SKIP_RETURN_CODE 77 TIMEOUT 120)

# Light groups end to end (README "Light groups"): the group layers add up
# to the beauty and survive merge and resume, relight weights them, and
# measure's groups add up, read back with oiiotool and exrheader.
add_test(NAME cli.light_groups_add_up_and_relight
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/light_groups_cli_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data/scenes/office-downlights.json ${CMAKE_CURRENT_BINARY_DIR}/light-groups)
set_tests_properties(cli.light_groups_add_up_and_relight PROPERTIES LABELS render SKIP_RETURN_CODE 77 TIMEOUT 120)

# The ACES pipeline's own tools read Phosphor's files (issue 17, items 3
# and 4): the OpenColorIO project's CG and studio configs found by roles
# and defaults, oiiotool converting and previewing the XYZ layers the same
# way, the SMPTE ST 2065-4 container, non-linear spaces refused.
add_test(NAME cli.aces_pipeline_tools_agree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/aces_interop_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/aces-interop)
set_tests_properties(cli.aces_pipeline_tools_agree PROPERTIES LABELS render SKIP_RETURN_CODE 77 TIMEOUT 120)

# A crop is the EXR's data window (issue 17): exrheader and oiiotool read
# its windows, its pixels equal the whole render's same pixels, previews and
# compare take the crop; cropped renders resume and merge. Skipped without
# the utilities.
add_test(NAME cli.crop_is_the_data_window
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/crop_window_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/crop-window)
add_test(NAME cli.cropped_renders_resume_and_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/crop_resume_merge_test.sh $<TARGET_FILE:phosphor>
          ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/crop-resume-merge)
set_tests_properties(cli.crop_is_the_data_window cli.cropped_renders_resume_and_merge PROPERTIES
  LABELS render SKIP_RETURN_CODE 77 TIMEOUT 300)

# The longest tests start first: on a fresh build ctest has no timings, runs
# in order, and a long test started late ran alone at the end (the resume
# test's 174 s under ASan; validation.mitsuba's 156 s).
set_tests_properties(cli.resume_equals_the_uninterrupted_render cli.cropped_renders_resume_and_merge
  slurm.four_task_array_then_merge PROPERTIES COST 1000)
# Under the sanitizers they render a fifth of the samples (render_checks.sh,
# spp): at full counts they took 218 s and 124 s of the ASan stage's 398 s.
if(PHOSPHOR_SANITIZE)
  set_tests_properties(cli.resume_equals_the_uninterrupted_render cli.cropped_renders_resume_and_merge
    PROPERTIES ENVIRONMENT PHOSPHOR_TEST_SPP_DIVISOR=5)
endif()
if(NOT PHOSPHOR_SANITIZE)
  set_tests_properties(validation.mitsuba PROPERTIES COST 2000)
endif()

# What the sanitizer run builds (setup.sh --sanitize): the binaries of the
# unit, render and slurm labels, which it runs. Build `all` in build-asan to
# run the stat and validation labels under the sanitizers too.
add_custom_target(phosphor_sanitizer_suite DEPENDS phosphor phosphor_unit_tests phosphor_scene_tests
  phosphor_cli_tests phosphor_render_tests phosphor_hot_path_tests)
