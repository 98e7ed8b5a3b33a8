# SPDX-License-Identifier: Apache-2.0
# Install rules for data and desktop integration, and the Debian package (CPack).
set(TS_DATA_DEST "${CMAKE_INSTALL_DATADIR}/tamp-studio")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/assets/" DESTINATION "${TS_DATA_DEST}/assets"
        PATTERN ".gitkeep" EXCLUDE)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/worlds/" DESTINATION "${TS_DATA_DEST}/worlds"
        FILES_MATCHING PATTERN "*.xml")
# The user guide and its screenshots: Help ▸ User Guide shows them (core::findDataFile).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${TS_DATA_DEST}/docs"
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(FILES tamp-studio.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES tamp-studio.svg
        DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
install(FILES io.github.tamp_studio.metainfo.xml DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")

set(CPACK_PACKAGE_NAME "tamp-studio")
set(CPACK_PACKAGE_VENDOR "tamp-studio developers")
set(CPACK_PACKAGE_CONTACT "tamp-studio developers <dev@tamp-studio.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Task-and-motion planning studio for the TIAGo robot")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# Runtime dependencies are computed from the binaries by dpkg-shlibdeps. CLI11 and
# nlohmann-json are header-only build dependencies (scripts/setup-deps): nothing at runtime.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "An editor and planner for the PAL Robotics TIAGo mobile manipulator.\n Build tabletop and shelf worlds, set goals by clicking, and solve them with\n a task-and-motion loop: a PDDL planner, collision-aware IK, RRT arm paths and\n base navigation, with inference that learns from geometric failures.")
# The binaries are built with debug info (RelWithDebInfo); the package installs them
# stripped and ships the symbols the Debian way: a tamp-studio-dbgsym .ddeb with split debug
# files under /usr/lib/debug/.build-id/ (gdb and debuginfod find them by build id).
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
set(CPACK_GENERATOR "DEB")
include(CPack)
