# Host modules, each a folder with one responsibility (see README "Architecture").
# Only platform/ includes GLFW or EGL (and window/, through Dear ImGui's GLFW backend); only
# image/ includes OpenImageIO; only model/ Assimp; only window/ Dear ImGui; only import/ pugixml.
# Order matters: a module's dependencies come before it.
foreach(module core workspace manifest image scene model platform gl plugin import reload reference render bench window app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
