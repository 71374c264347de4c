# Shaders are compiled into the binary so that `illum` runs from anywhere; the sources stay plain files.
function(illum_embed_shaders target)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DROOT=${CMAKE_SOURCE_DIR}/shaders
            "-DFILES=${ARGN}" -P ${CMAKE_SOURCE_DIR}/cmake/WriteShaderTable.cmake
    DEPENDS ${ARGN} ${CMAKE_SOURCE_DIR}/cmake/WriteShaderTable.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
