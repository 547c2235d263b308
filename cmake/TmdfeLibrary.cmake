# tmdfe_library(<target> <alias> <folder> SOURCES ... [PUBLIC ...] [PRIVATE ...])
#
# One library of the tree: explicit sources, its dependencies as imported or tmdfe targets,
# the shared warnings, and a public include path of its own. Headers are included as
# "<folder>/<file>.h" (e.g. "fem/model.h", "study/case/case.h"); the include directory
# (build/include/<target>) holds a single link <folder> -> the source folder, so a header
# resolves only in targets that link the library that owns it: a layer cannot include from a
# library it does not depend on.
function(tmdfe_library target alias folder)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${target} ${L_SOURCES})
  add_library(${alias} ALIAS ${target})
  set(inc "${PROJECT_BINARY_DIR}/include/${target}")
  get_filename_component(parent "${inc}/${folder}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  if(NOT EXISTS "${inc}/${folder}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${inc}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${inc}>")
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} tmdfe_warnings)
endfunction()
