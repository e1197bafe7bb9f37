# cmake --install puts the programs, the desktop entry, the icon, the docs and the demo scenes
# in the standard places; cpack -G DEB makes a package depending on the Debian packages used.
include(GNUInstallDirs)
install(TARGETS patchwork-cli patchwork-import RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(PATCHWORK_BUILD_GUI)
  install(TARGETS patchwork RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES resources/patchwork.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES resources/icons/patchwork.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES resources/icons/patchwork-256.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME patchwork.png)
endif()
install(FILES README.md docs/s3d.md docs/architecture.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(GLOB demo_scenes ${PROJECT_SOURCE_DIR}/scenes/*.s3d)
install(FILES ${demo_scenes} DESTINATION ${CMAKE_INSTALL_DATADIR}/patchwork/scenes)

set(CPACK_PACKAGE_NAME patchwork)
set(CPACK_PACKAGE_VENDOR "Patchwork")
set(CPACK_PACKAGE_CONTACT "Patchwork developers <patchwork@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The runtime libraries of the Debian 12 packages the build links (shlibdeps would need
# dpkg-shlibdeps to see every library; the list is short and stated).
if(PATCHWORK_WITH_OPENCASCADE)
  set(occt_depends ", libocct-data-exchange-7.6, libocct-modeling-algorithms-7.6, libocct-modeling-data-7.6, libocct-foundation-7.6")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libqt6core6 (>= 6.4), libqt6gui6 (>= 6.4), libqt6widgets6 (>= 6.4), libqt6opengl6 (>= 6.4), libqt6openglwidgets6 (>= 6.4), libembree3-3, libhwy1, libgmp10, libmpfr6${occt_depends}, libopenimageio2.4, libopenmesh1, libtbb12, libgl1, qt6-qpa-plugins")
include(CPack)
