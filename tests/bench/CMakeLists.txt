# Google Benchmark executables (speed is measured here, never in a timed test).
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(b ${benches})
  get_filename_component(name ${b} NAME_WE)
  add_executable(${name} ${b})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE rotorwake::app benchmark::benchmark OpenMP::OpenMP_CXX)
endforeach()
# Compiled like the kernel (solver/CMakeLists.txt): without errno semantics sqrt vectorises.
set_source_files_properties(machine_peak_bench.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
