# rotorwake::common — what every module shares: the Status its operations return. Header-only;
# it depends on nothing but the standard library.
add_library(rotorwake_common INTERFACE)
add_library(rotorwake::common ALIAS rotorwake_common)
target_include_directories(rotorwake_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
