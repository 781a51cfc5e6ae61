# libFuzzer target for the protocol decoder (tests/fuzz/protocol_decoder_fuzz.cpp), run by
# ctest for a fixed number of iterations (label `protocol`). libFuzzer needs clang: the
# target uses the project's compiler when that is clang, else a clang++ found on the PATH,
# else it is skipped. Only the protocol sources are compiled in (no OpenCV/Eigen needed).
set(AIMLOOP_FUZZ_RUNS 200000 CACHE STRING "libFuzzer iterations of the protocol decoder test")

set(_tracker ${CMAKE_SOURCE_DIR}/tracker)
set(_fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/protocol_decoder_fuzz.cpp
    ${_tracker}/protocol/crc.cpp
    ${_tracker}/protocol/frame_codec.cpp
    ${_tracker}/protocol/messages.cpp
    ${_tracker}/protocol/clock_sync.cpp)
# _GLIBCXX_SANITIZE_VECTOR lets ASan see reads past a std::vector's size within its capacity.
set(_fuzz_compile_flags -g -O1 -fno-omit-frame-pointer -D_GLIBCXX_SANITIZE_VECTOR
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(_fuzz_exe "")

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(protocol_decoder_fuzz ${_fuzz_sources})
  target_include_directories(protocol_decoder_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(protocol_decoder_fuzz PRIVATE ${_fuzz_compile_flags})
  target_link_options(protocol_decoder_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set(_fuzz_exe $<TARGET_FILE:protocol_decoder_fuzz>)
else()
  find_program(AIMLOOP_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
  if(AIMLOOP_CLANGXX)
    file(GLOB _fuzz_headers CONFIGURE_DEPENDS ${_tracker}/protocol/*.hpp)
    set(_fuzz_bin_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
    if(NOT _fuzz_bin_dir)
      set(_fuzz_bin_dir ${CMAKE_CURRENT_BINARY_DIR})
    endif()
    file(MAKE_DIRECTORY ${_fuzz_bin_dir})
    set(_fuzz_exe ${_fuzz_bin_dir}/protocol_decoder_fuzz)
    add_custom_command(
      OUTPUT ${_fuzz_exe}
      COMMAND ${AIMLOOP_CLANGXX} -std=c++17 -Wall -Wextra -Wshadow -Werror ${_fuzz_compile_flags}
              -I${CMAKE_SOURCE_DIR} ${_fuzz_sources} -o ${_fuzz_exe}
      DEPENDS ${_fuzz_sources} ${_fuzz_headers}
      COMMENT "Building protocol_decoder_fuzz with ${AIMLOOP_CLANGXX} (libFuzzer)"
      VERBATIM)
    add_custom_target(protocol_decoder_fuzz ALL DEPENDS ${_fuzz_exe})
  else()
    message(STATUS "protocol_decoder_fuzz: no clang++ found, fuzz test skipped")
  endif()
endif()

if(_fuzz_exe)
  set(_fuzz_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts)
  file(MAKE_DIRECTORY ${_fuzz_artifacts})
  # No corpus directory: a fixed seed and an empty start make the run reproducible.
  add_test(NAME protocol.decoder_fuzz
           COMMAND ${_fuzz_exe} -runs=${AIMLOOP_FUZZ_RUNS} -seed=1 -max_len=2048
                   -rss_limit_mb=2048 -artifact_prefix=${_fuzz_artifacts}/
           WORKING_DIRECTORY ${_fuzz_artifacts})
  set_tests_properties(protocol.decoder_fuzz PROPERTIES LABELS "protocol;fuzz" TIMEOUT 300)
endif()
