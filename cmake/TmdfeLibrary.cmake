# tmdfe_library(<target> <alias> <folder> SOURCES ... [PUBLIC ...] [PRIVATE ...])
#
# One library of the tree: explicit sources, its dependencies as imported or tmdfe targets,
# the shared warnings, and a public include path of its own. Headers are included as
# "<folder>/<file>.h" (e.g. "fem/model.h", "study/case/case.h"); the include directory
# (build/include/<target>) holds a single link <folder> -> the source folder, so a header
# resolves only in targets that link the library that owns it: a layer cannot include from a
# library it does not depend on.
#
# Installed (cmake/TmdfePackage.cmake): the library into lib/, exported as tmdfe::<alias name>
# in the export set tmdfeTargets, and the folder's headers (subfolders included) into
# include/tmdfe/<folder>/, so an installed "fem/model.h" is <prefix>/include/tmdfe/fem/model.h.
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
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${inc}>"
                                              "$<INSTALL_INTERFACE:${TMDFE_INSTALL_INCLUDEDIR}>")
  # The warnings are the tree's own business: not part of the exported interface.
  target_link_libraries(${target} PUBLIC ${L_PUBLIC}
                        PRIVATE ${L_PRIVATE} $<BUILD_INTERFACE:tmdfe_warnings>)
  tmdfe_install_library(${target} ${alias} ${folder})
endfunction()

# Installs a library target (also an INTERFACE one) under the export set tmdfeTargets as
# tmdfe::<name> (the part of `alias` after "tmdfe::"), and the headers of `folder` once (two
# libraries may share a folder: mesh/, absorber/).
function(tmdfe_install_library target alias folder)
  string(REPLACE "tmdfe::" "" export_name "${alias}")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT tmdfeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(folder)
    get_property(done GLOBAL PROPERTY TMDFE_INSTALLED_HEADER_FOLDERS)
    if(NOT folder IN_LIST done)
      set_property(GLOBAL APPEND PROPERTY TMDFE_INSTALLED_HEADER_FOLDERS ${folder})
      install(DIRECTORY "${PROJECT_SOURCE_DIR}/${folder}/"
              DESTINATION "${TMDFE_INSTALL_INCLUDEDIR}/${folder}"
              FILES_MATCHING PATTERN "*.h")
    endif()
  endif()
endfunction()
