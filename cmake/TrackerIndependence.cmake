# The production tracker must build and run without the simulator: fail the configure step
# if a tracker target links, or a tracker source or header includes, any simulator piece.
set(_simulator_libraries "mujoco|EGL|OpenGL|aimloop_sim")
set(_simulator_includes "#include *[<\"](mujoco/|EGL/|GL/|sim/)")

function(aimloop_require_tracker_independence target)
  get_target_property(_links ${target} LINK_LIBRARIES)
  foreach(_lib IN LISTS _links)
    if(_lib MATCHES "${_simulator_libraries}")
      message(FATAL_ERROR "${target} links ${_lib}: the production tracker must not depend on the simulator")
    endif()
  endforeach()
  file(GLOB_RECURSE _files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*
       ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
  foreach(_file IN LISTS _files)
    file(STRINGS ${_file} _bad REGEX "${_simulator_includes}")
    if(_bad)
      message(FATAL_ERROR "${_file} includes a simulator header: ${_bad}")
    endif()
  endforeach()
endfunction()
