# rotorwake_add_module(<name> SOURCES <dir> INCLUDE <dir> [HEADERS_PRIVATE <dir>]
#                      [PUBLIC <targets>…] [PRIVATE <targets>…] [EXCLUDE <file>…])
# One library per module: every <dir>/*.cc (a new file builds without editing CMake, so parallel
# work does not collide in one list), target rotorwake_<name> with alias rotorwake::<name>, its
# public headers under INCLUDE. It links exactly the targets it names: a module can include only
# what it links, so CMake enforces the layering (docs/design.md §2).
function(rotorwake_add_module name)
  cmake_parse_arguments(M "" "SOURCES;INCLUDE;HEADERS_PRIVATE" "PUBLIC;PRIVATE;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${M_SOURCES}/*.cc)
  foreach(file ${M_EXCLUDE})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${M_SOURCES}/${file})
  endforeach()
  add_library(rotorwake_${name} ${sources})
  add_library(rotorwake::${name} ALIAS rotorwake_${name})
  # The source tree's headers while building; the installed ones for a find_package user.
  target_include_directories(rotorwake_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${M_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(M_HEADERS_PRIVATE)
    target_include_directories(rotorwake_${name}
      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${M_HEADERS_PRIVATE})
  endif()
  target_link_libraries(rotorwake_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
endfunction()
