# cmake --install: the tools (bin/), the room libraries (lib/, exported as
# GraspHTK::ROOM), their headers (include/grasphtk/ROOM-PATH/*.h), the
# CMake package (lib/cmake/GraspHTK) and a pkg-config file; cpack makes a
# Debian package of the same, a man page per tool and (with Doxygen) the
# API documentation. Included after the rooms and tools exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ${GHTK_ROOMS} EXPORT GraspHTKTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grasphtk ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${TOOL_TARGETS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir htkio hmmdefs lattice transcription tools grasp)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grasphtk
          FILES_MATCHING PATTERN "*.h")
endforeach()

set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/GraspHTK)
install(EXPORT GraspHTKTargets NAMESPACE GraspHTK:: DESTINATION ${cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/GraspHTKConfig.cmake.in
  ${PROJECT_BINARY_DIR}/GraspHTKConfig.cmake INSTALL_DESTINATION ${cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/GraspHTKConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/GraspHTKConfig.cmake
              ${PROJECT_BINARY_DIR}/GraspHTKConfigVersion.cmake DESTINATION ${cmake_dir})

# pkg-config: the static room libraries in link order (users first), then
# what they link to.
set(GHTK_PC_LIBS "")
foreach(room tools grasp decoder network wordnet train edit mmf model scoring editing statistics parm
             coding wave dict slf labels base)
  string(APPEND GHTK_PC_LIBS " -lghtk_${room}")
endforeach()
set(GHTK_PC_DEPS "-lboost_program_options -lsndfile -pthread")  # static libraries need them
configure_file(${PROJECT_SOURCE_DIR}/cmake/grasphtk.pc.in ${PROJECT_BINARY_DIR}/grasphtk.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/grasphtk.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME grasphtk)
set(CPACK_PACKAGE_CONTACT "GraspHTK developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "HTK 3.4.1-compatible HMM tools and libraries")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libboost-program-options1.74.0, libsndfile1, libeigen3-dev")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)

# A man page per tool, made from its own usage text (cmake/man_page.sh).
set(man_pages "")
foreach(tool ${TOOL_TARGETS})
  set(page ${PROJECT_BINARY_DIR}/man/${tool}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND sh ${PROJECT_SOURCE_DIR}/cmake/man_page.sh ${tool} $<TARGET_FILE:${tool}> ${page}
    DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/cmake/man_page.sh VERBATIM)
  list(APPEND man_pages ${page})
endforeach()
add_custom_target(man_pages ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# API documentation from the public headers: cmake --build build --target
# docs (build/html/index.html), when Doxygen is installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_FILE_PATTERNS *.h)
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR})
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_WARN_LOGFILE ${PROJECT_BINARY_DIR}/doxygen-warnings.txt)
  doxygen_add_docs(docs ${PROJECT_SOURCE_DIR}/htkio ${PROJECT_SOURCE_DIR}/hmmdefs
                   ${PROJECT_SOURCE_DIR}/lattice ${PROJECT_SOURCE_DIR}/transcription
                   ${PROJECT_SOURCE_DIR}/tools ${PROJECT_SOURCE_DIR}/grasp
                   COMMENT "API documentation in ${PROJECT_BINARY_DIR}/html")
endif()
