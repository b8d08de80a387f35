# Project-wide compile settings applied to every swarm-inspect target through si_set_options().
add_library(si_options INTERFACE)
target_compile_options(si_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  # Same floating-point results whatever the optimiser fuses: determinism across builds.
  -ffp-contract=off)
if(SI_WARNINGS_AS_ERRORS)
  target_compile_options(si_options INTERFACE -Werror)
endif()
if(SI_SANITIZE)
  target_compile_options(si_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                              -fno-sanitize-recover=undefined)
  target_link_options(si_options INTERFACE -fsanitize=address,undefined)
endif()
if(SI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SI_FUZZ needs clang with libFuzzer (found ${CMAKE_CXX_COMPILER_ID}); "
                        "use the 'fuzz' preset or -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Libraries get coverage instrumentation without libFuzzer's main(); fuzz/ links the targets with
  # -fsanitize=fuzzer. Any UB aborts, so that the fuzzer reports it as a finding.
  target_compile_options(si_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                              -fno-sanitize-recover=undefined)
  target_link_options(si_options INTERFACE -fsanitize=address,undefined)
endif()
