# The production tracker. Depends on OpenCV, Eigen, yaml-cpp, fmt/spdlog only: never on the simulator.
file(GLOB TRACKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tracker STATIC ${TRACKER_SOURCES})
target_include_directories(tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tracker PUBLIC ${OpenCV_LIBS} Eigen3::Eigen yaml-cpp fmt::fmt spdlog::spdlog)
include(GNUInstallDirs)
target_compile_definitions(tracker PUBLIC
  TRACKER_DEFAULT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml"
  TRACKER_INSTALLED_CONFIG="${CMAKE_INSTALL_FULL_DATADIR}/armor_tracker/default.yaml")
set_target_properties(tracker PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Build-level guard: the tracker must not link or include the simulator side.
include(${CMAKE_SOURCE_DIR}/cmake/TrackerIndependence.cmake)
aimloop_require_tracker_independence(tracker)

file(GLOB TRACKER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(TRACKER_APP_SOURCES)
  add_executable(armor_tracker ${TRACKER_APP_SOURCES})
  target_link_libraries(armor_tracker PRIVATE tracker CLI11::CLI11)
  # The robot's package (component "tracker"): the binary, its config, the protocol doc.
  install(TARGETS armor_tracker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tracker)
  install(FILES config/default.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/armor_tracker COMPONENT tracker)
  install(FILES PROTOCOL.md ${CMAKE_SOURCE_DIR}/docs/deploy.md
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/armor-tracker COMPONENT tracker)
endif()
