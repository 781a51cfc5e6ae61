# The production tracker must build and run without the simulator, and its stages depend one
# way: fail the configure step if a tracker target links, or one of its folder's files
# includes, anything its stage may not use.
set(_simulator_libraries "mujoco|EGL|OpenGL|aimloop_")
set(_simulator_includes "#include *[<\"](mujoco/|EGL/|GL/|sim/)")
# Per stage, the tracker folders its files may not include. The core stages know no device
# and no simulator; only the simlink folder knows the simulator's lockstep.
set(_forbidden_protocol "core|perception|estimation|control|pipeline|drivers|app|simlink")
set(_forbidden_core "perception|estimation|control|pipeline|protocol|drivers|app|simlink")
set(_forbidden_perception "estimation|control|pipeline|protocol|drivers|app|simlink")
set(_forbidden_estimation "control|pipeline|protocol|drivers|app|simlink")
set(_forbidden_control "pipeline|protocol|drivers|app|simlink")
set(_forbidden_pipeline "protocol|drivers|app|simlink")
set(_forbidden_eval "protocol|drivers|app|simlink")
set(_forbidden_drivers "app|simlink")
set(_forbidden_app "simlink")
set(_forbidden_simlink "app")

function(_aimloop_check_includes file pattern why)
  file(STRINGS ${file} _bad REGEX "${pattern}")
  if(_bad)
    message(FATAL_ERROR "${file} includes ${_bad}: ${why}")
  endif()
endfunction()

# target: the CMake target; stage: its folder under tracker/.
function(aimloop_require_tracker_independence target stage)
  get_target_property(_links ${target} LINK_LIBRARIES)
  foreach(_lib IN LISTS _links)
    if(_lib MATCHES "${_simulator_libraries}")
      message(FATAL_ERROR "${target} links ${_lib}: the production tracker must not depend on the simulator")
    endif()
  endforeach()
  file(GLOB _files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tracker/${stage}/*.cpp
       ${CMAKE_SOURCE_DIR}/tracker/${stage}/*.hpp)
  foreach(_file IN LISTS _files)
    _aimloop_check_includes(${_file} "${_simulator_includes}"
                            "the production tracker must not depend on the simulator")
    _aimloop_check_includes(${_file} "#include *[<\"]tracker/(${_forbidden_${stage}})/"
                            "tracker/${stage} may not use that stage")
    if(stage STREQUAL "protocol")
      _aimloop_check_includes(${_file} "#include *[<\"](opencv2|Eigen)/"
                              "the protocol builds without OpenCV and Eigen (the fuzzer links only it)")
    endif()
  endforeach()
endfunction()
