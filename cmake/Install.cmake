# `cmake --install`: the binary, its man page and bash/zsh completions, all generated at build
# time by running the built binary (so they match --help); and CPack's Debian package
# (`cmake --build build --target package`, or tools/build-deb.sh).
include(GNUInstallDirs)

set(_share ${CMAKE_BINARY_DIR}/share)
add_custom_command(OUTPUT ${_share}/pbrender.1.gz
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${_share}
                   COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pbrender> -DARGS=man -DOUT=${_share}/pbrender.1 -DGZIP=1
                           -P ${CMAKE_SOURCE_DIR}/cmake/RunToFile.cmake
                   DEPENDS pbrender ${CMAKE_SOURCE_DIR}/cmake/RunToFile.cmake
                   COMMENT "Generating the man page from pbrender's command-line definitions" VERBATIM)
foreach(_shell bash zsh)
  add_custom_command(OUTPUT ${_share}/completion.${_shell}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${_share}
                     COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pbrender> "-DARGS=completion ${_shell}"
                             -DOUT=${_share}/completion.${_shell} -P ${CMAKE_SOURCE_DIR}/cmake/RunToFile.cmake
                     DEPENDS pbrender ${CMAKE_SOURCE_DIR}/cmake/RunToFile.cmake
                     COMMENT "Generating the ${_shell} completion" VERBATIM)
endforeach()
add_custom_target(pbr_install_files ALL
                  DEPENDS ${_share}/pbrender.1.gz ${_share}/completion.bash ${_share}/completion.zsh)

install(TARGETS pbrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The OpenImageIO and Embree modules, dlopen'ed from <prefix>/lib/pbrender/ (core/plugin_module.h).
install(TARGETS pbrender_oiio pbrender_embree LIBRARY DESTINATION lib/pbrender)
install(FILES ${_share}/pbrender.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${_share}/completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME pbrender)
# zsh looks in share/zsh/vendor-completions under /usr (Debian's packages) and in
# share/zsh/site-functions under other prefixes (/usr/local): decided when installing, since
# CPack installs with prefix /usr.
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(_zsh_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions\")
  else()
    set(_zsh_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/zsh/site-functions\")
  endif()
  file(INSTALL \"${_share}/completion.zsh\" DESTINATION \"\${_zsh_dir}\" RENAME _pbrender)
")

# Debian package: dpkg-shlibdeps declares the shared libraries' packages; a Vulkan driver is
# needed at run time (lavapipe from mesa-vulkan-drivers on machines without a GPU).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pbrender)
set(CPACK_PACKAGE_VENDOR "pbrender")
set(CPACK_PACKAGE_CONTACT "pbrender maintainers <pbrender@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "headless, physically based renderer for glTF 2.0 scenes")
set(CPACK_PACKAGE_DESCRIPTION "Renders JSON scenes of glTF 2.0 models, environments and lights offscreen with Vulkan (Cook-Torrance/GGX, image-based lighting) to linear EXR and tone-mapped PNG, and compares images for regression tests (FLIP, JUnit, HTML reports).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "vulkan-validationlayers")
set(CPACK_STRIP_FILES ON)
include(CPack)
