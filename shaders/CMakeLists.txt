# GLSL -> SPIR-V at build time (never committed). Each shader becomes a C header holding a
# uint32_t array (glslangValidator --vn), so the executable does not depend on the build tree;
# --depfile makes edits to shaders/include/*.h rebuild the shaders that include them.
set(ISD_SHADER_OUT ${CMAKE_BINARY_DIR}/generated/shaders)
file(MAKE_DIRECTORY ${ISD_SHADER_OUT})

set(ISD_SHADERS gbuffer.vert gbuffer.frag shade.comp)
set(ISD_SHADER_HEADERS "")
foreach(shader ${ISD_SHADERS})
  string(REPLACE "." "_" symbol ${shader})
  set(header ${ISD_SHADER_OUT}/${symbol}.spv.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/include
            --vn kSpirv_${symbol} --depfile ${header}.d
            -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPFILE ${header}.d
    COMMENT "glslang ${shader}"
    VERBATIM)
  list(APPEND ISD_SHADER_HEADERS ${header})
endforeach()
add_custom_target(isd_shader_headers DEPENDS ${ISD_SHADER_HEADERS})

add_library(isd_shaders INTERFACE)
add_dependencies(isd_shaders isd_shader_headers)
target_include_directories(isd_shaders INTERFACE ${CMAKE_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/include)
