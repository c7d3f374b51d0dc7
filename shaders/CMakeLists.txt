# GLSL -> SPIR-V at build time (never committed). Each shader becomes a C header holding a
# uint32_t array (glslangValidator --vn), so the executable does not depend on the build tree;
# --depfile makes edits to shaders/include/* rebuild the shaders that include them.
set(ISD_SHADER_OUT ${CMAKE_BINARY_DIR}/generated/shaders)
file(MAKE_DIRECTORY ${ISD_SHADER_OUT})

set(ISD_SHADERS gbuffer.vert gbuffer.frag shade.comp curvature.comp isd.comp tonemap.comp fxaa.comp cubemap.comp residual.comp
                fma_peak.comp)
set(ISD_SHADER_HEADERS "")
foreach(shader ${ISD_SHADERS})
  string(REPLACE "." "_" symbol ${shader})
  set(header ${ISD_SHADER_OUT}/${symbol}.spv.h)
  # The build-time ISD shader is the generic variant (loops, buffer reads); run-time variants with
  # baked-in constants replace include/generic/isd_env_bands.glsl (src/render/isd_shader_source).
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/include
            -I${CMAKE_CURRENT_SOURCE_DIR}/include/generic
            --vn kSpirv_${symbol} --depfile ${header}.d
            -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPFILE ${header}.d
    COMMENT "glslang ${shader}"
    VERBATIM)
  list(APPEND ISD_SHADER_HEADERS ${header})
endforeach()

set(ISD_EMBEDDED ${CMAKE_CURRENT_SOURCE_DIR}/isd.comp ${CMAKE_CURRENT_SOURCE_DIR}/include/shared.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/include/pixel_lists.glsl)
set(ISD_EMBED_HEADER ${ISD_SHADER_OUT}/embedded_sources.h)
add_custom_command(
  OUTPUT ${ISD_EMBED_HEADER}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${ISD_EMBEDDED}" -DOUTPUT=${ISD_EMBED_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sources.cmake
  DEPENDS ${ISD_EMBEDDED} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sources.cmake
  COMMENT "embedding shader sources"
  VERBATIM)
add_custom_target(isd_shader_headers DEPENDS ${ISD_SHADER_HEADERS} ${ISD_EMBED_HEADER})

add_library(isd_shaders INTERFACE)
add_dependencies(isd_shaders isd_shader_headers)
target_include_directories(isd_shaders INTERFACE ${CMAKE_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/include)
