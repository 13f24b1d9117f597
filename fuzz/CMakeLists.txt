# libFuzzer targets for every parser of untrusted files. Built only with
# -DPARTSCOPE_BUILD_FUZZERS=ON and clang, in a build folder of their own, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPARTSCOPE_SANITIZE=address,undefined \
#     -DPARTSCOPE_BUILD_FUZZERS=ON -DPARTSCOPE_BUILD_GUI=OFF -DPARTSCOPE_BUILD_TESTS=OFF
#   ninja -C build-fuzz partscope-fuzzers && fuzz/smoke.sh build-fuzz
# (build the partscope-fuzzers target: the default target also builds the CLI and the benchmarks)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PARTSCOPE_BUILD_FUZZERS needs clang (libFuzzer); configure with CC=clang CXX=clang++")
endif()
if(NOT PARTSCOPE_SANITIZE)
  message(WARNING "fuzzers without PARTSCOPE_SANITIZE=address,undefined find crashes only, not memory errors")
endif()

# Coverage instrumentation for the library under test (the sanitizers come from partscope_flags).
# The parsers live in partscope_mesh, so a fuzz build compiles that and not the rest of core.
target_compile_options(partscope_mesh PRIVATE -fsanitize=fuzzer-no-link)

add_custom_target(partscope-fuzzers)
foreach(format off obj ply stl gltf labels_txt seg json vocabulary vertex points partnet)
  add_executable(fuzz_${format} fuzz_${format}.cpp)
  target_link_libraries(fuzz_${format} PRIVATE partscope_mesh)
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  partscope_target_defaults(fuzz_${format})
  add_dependencies(partscope-fuzzers fuzz_${format})
endforeach()
