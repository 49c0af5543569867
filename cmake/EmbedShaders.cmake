# Embeds every file under shaders/ into a generated C++ source so installed
# binaries need no shader directory. In a source tree the files on disk win
# (hot reload); see render/gl/shader_source.cpp.
function(eyetooth_embed_shaders out_var)
  file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS
       "${PROJECT_SOURCE_DIR}/shaders/*.glsl"
       "${PROJECT_SOURCE_DIR}/shaders/*.vert"
       "${PROJECT_SOURCE_DIR}/shaders/*.frag"
       "${PROJECT_SOURCE_DIR}/shaders/*.h")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUT=${out}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
