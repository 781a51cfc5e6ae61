cmake_minimum_required(VERSION 3.25)
project(aimloop VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AIMLOOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AIMLOOP_BUILD_SIM "Build the simulator harness (needs MuJoCo and EGL)" ON)
option(AIMLOOP_BUILD_TESTS "Build tests" ON)
option(AIMLOOP_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
if(AIMLOOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

# Tracker dependencies: the production side needs only these.
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc calib3d videoio imgcodecs dnn)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)

set(AIMLOOP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Read-only shared folder (design, seed, real camera frames)")

add_subdirectory(tracker)

if(AIMLOOP_BUILD_SIM)
  find_package(mujoco 2.2.2 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
  find_package(nlohmann_json 3.11 REQUIRED)
  add_subdirectory(sim)
endif()

if(AIMLOOP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()

# Packaging: `cpack -G DEB` in the build folder makes armor-tracker_<version>_<arch>.deb with
# the tracker component only (binary, default config, protocol doc): what goes on the robot,
# with no MuJoCo or EGL dependency (shlibdeps computes the rest from the binary).
# Packaging installs what the build made; it never starts a build of its own.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aimloop)
set(CPACK_PACKAGE_CONTACT "aimloop developers <aimloop@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "RoboMaster armor tracker (detection, PnP, EKF, aim)")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL tracker)
set(CPACK_DEBIAN_TRACKER_PACKAGE_NAME armor-tracker)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
include(CPack)
