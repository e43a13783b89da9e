# toolsight_embed_shaders(TARGET t SOURCES a.vert b.frag ...)
# Compiles each GLSL file with glslangValidator (--target-env vulkan1.2, a depfile
# so #include edits rebuild) into a C header holding the SPIR-V words, in the
# build tree; the target includes them (no .spv in git, no runtime file paths).
function(toolsight_embed_shaders)
  cmake_parse_arguments(S "" "TARGET" "SOURCES" ${ARGN})
  set(outdir ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders)
  file(MAKE_DIRECTORY ${outdir})
  set(headers)
  foreach(src ${S_SOURCES})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(out ${outdir}/${name}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 --quiet --vn spv_${var}
              --depfile ${out}.d -o ${out} ${src}
      DEPENDS ${src}
      DEPFILE ${out}.d
      COMMENT "GLSL -> SPIR-V ${name}"
      VERBATIM)
    list(APPEND headers ${out})
  endforeach()
  target_sources(${S_TARGET} PRIVATE ${headers})
  target_include_directories(${S_TARGET} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
endfunction()
