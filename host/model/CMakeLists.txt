# Models from files: the only Assimp user. Produces a scene Mesh (no GL).
tamarin_add_module(model SOURCES model_import.cpp tangent_frames.cpp
  PUBLIC_LIBS tamarin::scene tamarin::workspace tamarin::core glm::glm
  PRIVATE_LIBS assimp::assimp)
