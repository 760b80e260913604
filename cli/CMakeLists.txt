# The application layer (docs/design.md §2), one library per job, each linking only what it
# includes; the `rotorwake` executable is main.cc over rotorwake::app.
#   rundir   the run-directory format: atomic files, CSV, VTK XML/PVD, manifest, writers/readers
#   casefile YAML case files → solver::Case: reader, loader, overrides, schedules, printer
#   figures  figures of a run or a live simulation, the in-run frame recorder
#   gallery  the gallery's manifest, fingerprints, records, page and process pool
#   app      the verbs (argv → options → library → exit code), logging, progress; only it has CLI11
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/rotorwake/cli/version.h @ONLY)
add_library(rotorwake_version INTERFACE)
target_include_directories(rotorwake_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

rotorwake_add_module(rundir SOURCES rundir INCLUDE rundir
  PUBLIC rotorwake::solver nlohmann_json::nlohmann_json rotorwake_version
  PRIVATE ZLIB::ZLIB)
rotorwake_add_module(casefile SOURCES casefile INCLUDE casefile
  PUBLIC rotorwake::solver rotorwake::rundir yaml-cpp nlohmann_json::nlohmann_json)
rotorwake_add_module(figures SOURCES figures INCLUDE figures
  PUBLIC rotorwake::solver rotorwake::render rotorwake::rundir rotorwake::casefile
  PRIVATE rotorwake::analysis rotorwake_version spdlog::spdlog)
rotorwake_add_module(gallery SOURCES gallery INCLUDE gallery
  PUBLIC rotorwake::casefile rotorwake::rundir
  PRIVATE rotorwake_version yaml-cpp spdlog::spdlog)
rotorwake_add_module(app SOURCES app INCLUDE app EXCLUDE main.cc
  PUBLIC rotorwake::solver rotorwake::render rotorwake::analysis rotorwake::rundir
    rotorwake::casefile rotorwake::figures rotorwake::gallery rotorwake_version
    CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX)

add_executable(rotorwake ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cc)
target_link_libraries(rotorwake PRIVATE rotorwake::app)
