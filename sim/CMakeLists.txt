# The simulation harness: one static library per stage (folder), then the aimloop CLI.
include(GNUInstallDirs)

# aimloop_sim_stage(NAME SOURCES file... DEPS target...): library aimloop_NAME from the listed
# sources of sim/NAME/, headers included as "sim/NAME/x.hpp".
function(aimloop_sim_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(aimloop_${name} STATIC ${ARG_SOURCES})
  target_include_directories(aimloop_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(aimloop_${name} PUBLIC ${ARG_DEPS})
endfunction()

# Child processes (the tracker executable, sweep runs, the plot script): POSIX only.
aimloop_sim_stage(process SOURCES child_process.cpp)
aimloop_sim_stage(world SOURCES robot_mjcf.cpp robot_types.cpp world.cpp motion.cpp smooth_steps.cpp
  evasive_motion.cpp calibration_error.cpp terrain.cpp chassis_rest.cpp terrain_mjcf.cpp
  DEPS tracker_core mujoco::mujoco)
# Only the files that read it: other objects stay identical across checkouts (ccache).
set_source_files_properties(world/robot_mjcf.cpp sweep/report.cpp PROPERTIES COMPILE_DEFINITIONS
  "AIMLOOP_MODELS_DIR=\"${CMAKE_SOURCE_DIR}/models\"")
aimloop_sim_stage(sensors
  SOURCES camera_model.cpp physical_camera.cpp noise_field.cpp imu_model.cpp frame_schedule.cpp
          ground_truth.cpp
  DEPS aimloop_world)
aimloop_sim_stage(plant
  SOURCES elastic_drive.cpp gimbal_firmware.cpp gimbal_mechanics.cpp gimbal_script_controller.cpp shooter.cpp
          barrel_heat.cpp projectile.cpp projectile_field.cpp armor_sensor.cpp simulated_mcu.cpp
  DEPS aimloop_world tracker_drivers)
aimloop_sim_stage(render
  SOURCES egl_context.cpp offscreen_renderer.cpp emitter_footprint.cpp chase_view.cpp
          video_overlay.cpp video_writer.cpp side_by_side.cpp tracer_spheres.cpp
  DEPS aimloop_sensors aimloop_plant tracker_pipeline OpenGL::EGL OpenGL::OpenGL)
aimloop_sim_stage(links
  SOURCES tracker_link.cpp exe_tracker_link.cpp serial_tracker_link.cpp oracle_target.cpp
          tracker_setup.cpp
  DEPS aimloop_sensors aimloop_plant aimloop_process tracker_app tracker_simlink)
aimloop_sim_stage(run
  SOURCES scenario_loader.cpp runner.cpp camera_pipeline.cpp run_timing.cpp metrics.cpp
          expectations.cpp result_file.cpp wilson_interval.cpp
  DEPS aimloop_links aimloop_render nlohmann_json::nlohmann_json)
# Classifier training data and labelled frames (`aimloop dataset`, docs/classifier.md).
aimloop_sim_stage(dataset
  SOURCES dataset_recorder.cpp dataset_command.cpp
  DEPS aimloop_run tracker_eval CLI11::CLI11)
aimloop_sim_stage(sweep
  SOURCES command.cpp hit_rate.cpp merge.cpp progress.cpp report.cpp result_check.cpp runner.cpp
          spec.cpp
  DEPS aimloop_run aimloop_process)
# `aimloop budget`: which factor of the realistic plant costs the hits (docs/match.md).
aimloop_sim_stage(budget
  SOURCES budget_factors.cpp budget_plan.cpp budget_table.cpp budget_command.cpp
  DEPS aimloop_sweep)
# `aimloop realism`: simulated twins of labelled real plates and their statistics.
aimloop_sim_stage(realism
  SOURCES calibration.cpp plate_pose.cpp plate_render.cpp plate_stats.cpp report.cpp command.cpp
  DEPS aimloop_run tracker_eval)

# Every stage, for tests and benchmarks.
add_library(aimloop_sim INTERFACE)
target_link_libraries(aimloop_sim INTERFACE aimloop_sweep aimloop_budget aimloop_dataset aimloop_realism)

add_executable(aimloop app/aimloop.cpp)
target_link_libraries(aimloop PRIVATE aimloop_sim CLI11::CLI11)
install(TARGETS aimloop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sim)
