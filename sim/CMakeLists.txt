# The simulation harness: MuJoCo world, EGL renderer, sensor and firmware models, runner, CLI.
include(GNUInstallDirs)
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(aimloop_sim STATIC ${SIM_SOURCES})
target_include_directories(aimloop_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aimloop_sim PUBLIC tracker mujoco::mujoco OpenGL::EGL OpenGL::OpenGL
  ${OpenCV_LIBS} Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(aimloop_sim PUBLIC AIMLOOP_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")

file(GLOB SIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(SIM_APP_SOURCES)
  add_executable(aimloop ${SIM_APP_SOURCES})
  target_link_libraries(aimloop PRIVATE aimloop_sim CLI11::CLI11)
  install(TARGETS aimloop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sim)
endif()
