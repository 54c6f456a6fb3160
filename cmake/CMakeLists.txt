# The installed SDK: the tamarin executable, the built-in plugins and their shaders, the plugin
# header and helpers, and two ways to build a plugin against them: a CMake package
# (find_package(Tamarin) → tamarin::plugin_api, tamarin_add_plugin()) and a pkg-config file
# (cc $(pkg-config --cflags tamarin-plugin) …).
include(CMakePackageConfigHelpers)

install(TARGETS tamarin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/host/include/tamarin/plugin.h
              ${PROJECT_SOURCE_DIR}/host/include/tamarin/plugin_helpers.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tamarin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${TAMARIN_INSTALL_DATADIR}/shaders)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/workspaces/ DESTINATION ${TAMARIN_INSTALL_DATADIR}/workspaces)

install(TARGETS tamarin_plugin_api EXPORT TamarinTargets)
install(EXPORT TamarinTargets NAMESPACE tamarin:: DESTINATION ${TAMARIN_INSTALL_CMAKEDIR})
configure_package_config_file(TamarinConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/TamarinConfig.cmake
  INSTALL_DESTINATION ${TAMARIN_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR TAMARIN_INSTALL_PLUGINDIR TAMARIN_INSTALL_DATADIR)
# The ABI is checked at load time (abi_version, struct sizes); the version file also refuses
# a consumer of another pointer size, which could not load into this host.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TamarinConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TamarinConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/TamarinConfigVersion.cmake
              TamarinPlugin.cmake
        DESTINATION ${TAMARIN_INSTALL_CMAKEDIR})

# pkg-config paths relative to ${pcfiledir}, so a moved prefix still works.
file(RELATIVE_PATH pc_prefix ${CMAKE_INSTALL_FULL_DATADIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(tamarin-plugin.pc.in ${CMAKE_CURRENT_BINARY_DIR}/tamarin-plugin.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tamarin-plugin.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
