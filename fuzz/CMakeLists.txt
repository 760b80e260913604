# Fuzzing (docs/design.md "Sanitizers and fuzzing"). One entry point per reader in targets/: the
# bytes of one input in, the reader's verdict out. The libFuzzer harnesses call them, and so does
# tests/fuzz/fuzz_regressions_test.cc, which replays every input of regressions/ in every build.
rotorwake_add_module(fuzz_targets SOURCES targets INCLUDE targets
  PUBLIC rotorwake::casefile rotorwake::rundir)
# Table files named by a case are looked for beside the gallery's cases (quickstop.yaml has one).
target_compile_definitions(rotorwake_fuzz_targets
  PRIVATE ROTORWAKE_FUZZ_TABLE_DIR="${CMAKE_SOURCE_DIR}/gallery")

# The harnesses: fuzz_<name> from <name>_fuzzer.cc, seeds in corpus/<name>/, crashers kept in
# regressions/<name>/. Built only where libFuzzer is: a sanitizer build with clang.
set(ROTORWAKE_FUZZERS case_loader table c81 vtp manifest CACHE INTERNAL "")
if(ROTORWAKE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Coverage feedback from the readers themselves, not only from the harness's own file.
  foreach(library rotorwake_rundir rotorwake_casefile rotorwake_fuzz_targets)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_custom_target(fuzzers)
  foreach(name ${ROTORWAKE_FUZZERS})
    add_executable(fuzz_${name} ${name}_fuzzer.cc)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE rotorwake::fuzz_targets)
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
endif()
