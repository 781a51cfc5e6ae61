# The production tracker: one static library per stage (folder), then the armor_tracker binary.
# Depends on OpenCV, Eigen, yaml-cpp, fmt/spdlog only: never on the simulator
# (cmake/TrackerIndependence.cmake checks it, and which stage may use which).
include(GNUInstallDirs)
include(${CMAKE_SOURCE_DIR}/cmake/TrackerIndependence.cmake)

# aimloop_tracker_stage(NAME SOURCES file... DEPS target...): library tracker_NAME from the
# listed sources of tracker/NAME/, headers included as "tracker/NAME/x.hpp".
function(aimloop_tracker_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(tracker_${name} STATIC ${ARG_SOURCES})
  target_include_directories(tracker_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(tracker_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(tracker_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  aimloop_require_tracker_independence(tracker_${name} ${name})
endfunction()

# Wire protocol: no OpenCV or Eigen (the fuzzer compiles just these sources).
aimloop_tracker_stage(protocol SOURCES crc.cpp frame_codec.cpp messages.cpp clock_sync.cpp)
aimloop_tracker_stage(core SOURCES types.cpp strict_yaml.cpp checked_number.cpp
  DEPS ${OpenCV_LIBS} Eigen3::Eigen yaml-cpp fmt::fmt)
aimloop_tracker_stage(perception
  SOURCES lit_pixels.cpp lit_blobs.cpp outer_outline.cpp light_bar.cpp armor_detector.cpp number_classifier.cpp pnp_solver.cpp
    known_pitch_pose.cpp plate_size_memory.cpp
  DEPS tracker_core)
aimloop_tracker_stage(estimation
  SOURCES attitude_ekf.cpp pose_history.cpp camera_extrinsics.cpp measurement_noise.cpp
          armor_cv_filter.cpp spinning_robot_filter.cpp own_motion.cpp moving_origin_target.cpp
  DEPS tracker_core)
aimloop_tracker_stage(control SOURCES ballistics.cpp aim_controller.cpp track_state_machine.cpp
  DEPS tracker_estimation)
aimloop_tracker_stage(pipeline SOURCES tracker_config.cpp tracker.cpp tracker_feeder.cpp
  DEPS tracker_perception tracker_estimation tracker_control)
# Only the file that reads them: other objects stay identical across checkouts (ccache).
# The config relative to the binary's folder finds the packaged copy under any prefix
# (CPack installs under /usr, not CMAKE_INSTALL_PREFIX).
file(RELATIVE_PATH _config_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/armor_tracker/default.yaml)
file(RELATIVE_PATH _model_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/armor_tracker/number_classifier.onnx)
set_source_files_properties(pipeline/tracker_config.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRACKER_DEFAULT_CONFIG=\"${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml\";TRACKER_INSTALLED_CONFIG=\"${CMAKE_INSTALL_FULL_DATADIR}/armor_tracker/default.yaml\";TRACKER_CONFIG_FROM_BINDIR=\"${_config_from_bindir}\";TRACKER_DEFAULT_MODEL=\"${CMAKE_SOURCE_DIR}/models/number_classifier.onnx\";TRACKER_INSTALLED_MODEL=\"${CMAKE_INSTALL_FULL_DATADIR}/armor_tracker/number_classifier.onnx\";TRACKER_MODEL_FROM_BINDIR=\"${_model_from_bindir}\"")
aimloop_tracker_stage(drivers
  SOURCES camera_registry.cpp v4l2_camera.cpp file_camera.cpp serial_port.cpp serial_log.cpp
          mcu_link.cpp clock_mapper.cpp message_conversions.cpp source_registry.cpp
          live_source.cpp replay_source.cpp
  DEPS tracker_protocol tracker_pipeline spdlog::spdlog)
aimloop_tracker_stage(app SOURCES frame_processor.cpp tracker_loop.cpp
  DEPS tracker_drivers)
aimloop_tracker_stage(simlink SOURCES sim_source.cpp diagnostics_wire.cpp
  DEPS tracker_drivers)

# Labelled-footage evaluation of the detector (label readers/writer, matching, tracker_eval).
aimloop_tracker_stage(eval
  SOURCES plate_labels.cpp class_map.cpp voc_labels.cpp labelled_dataset.cpp plate_matcher.cpp
          detector_eval.cpp eval_report.cpp
  DEPS tracker_pipeline)

# Everything the binary links, for tests and the simulator's in-process link.
add_library(tracker INTERFACE)
target_link_libraries(tracker INTERFACE tracker_app tracker_simlink tracker_eval)

add_executable(armor_tracker app/armor_tracker.cpp)
# The simulator's event source registers itself by URI scheme: keep its objects in the binary.
target_link_libraries(armor_tracker PRIVATE tracker_app "$<LINK_LIBRARY:WHOLE_ARCHIVE,tracker_simlink>"
  CLI11::CLI11)
# Target tracker_eval_bin (the library holds the name tracker_eval), binary bin/tracker_eval.
add_executable(tracker_eval_bin eval/tracker_eval_main.cpp)
target_link_libraries(tracker_eval_bin PRIVATE tracker_eval CLI11::CLI11)
set_target_properties(tracker_eval_bin PROPERTIES OUTPUT_NAME tracker_eval)

# The robot's package (component "tracker"): the binary, its config, the protocol doc.
install(TARGETS armor_tracker tracker_eval_bin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tracker)
install(FILES config/default.yaml ${CMAKE_SOURCE_DIR}/models/number_classifier.onnx
        DESTINATION ${CMAKE_INSTALL_DATADIR}/armor_tracker COMPONENT tracker)
install(FILES PROTOCOL.md ${CMAKE_SOURCE_DIR}/docs/deploy.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/armor-tracker COMPONENT tracker)
