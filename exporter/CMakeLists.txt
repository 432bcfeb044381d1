# keyanim_exporter: rigs in (Assimp) and out (glTF via tinygltf, BVH by hand).
# The only target that includes Assimp or tinygltf.
file(GLOB_RECURSE KEYANIM_EXPORTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(keyanim_exporter STATIC ${KEYANIM_EXPORTER_SOURCES})
add_library(keyanim::exporter ALIAS keyanim_exporter)
target_include_directories(keyanim_exporter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(keyanim_exporter
  PUBLIC keyanim_core
  PRIVATE assimp::assimp TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json keyanim_warnings)
