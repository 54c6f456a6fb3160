tamarin_add_module(render
  SOURCES gpu_mesh.cpp texture_library.cpp texture_source.cpp frame_target.cpp technique_plan.cpp pass_plan.cpp
          technique_renderer.cpp workspace_renderer.cpp uniform_plan.cpp uniform_upload.cpp
          semantic_value.cpp
  PUBLIC_LIBS tamarin::gl tamarin::plugin tamarin::manifest tamarin::scene tamarin::model tamarin::image)
