# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (RVR_FUZZ, clang): scripts/fuzz.sh TARGET SECONDS builds and runs one.
# Seeds are in corpus/TARGET/; tests/fuzz/README.md says how a crash becomes a test.
foreach(target obj json generator)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_folder.cpp)
  target_link_libraries(fuzz_${target} PRIVATE rvr_common)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
