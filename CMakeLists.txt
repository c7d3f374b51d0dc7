cmake_minimum_required(VERSION 3.22)
project(isd_reflections LANGUAGES C CXX)

# Antialiased mirror reflections by isotropic decomposition (Soler, Bagher, Nowrouzezahrai 2015).
# Layout: src/core (shared types) -> src/sh (Vulkan-free math core) and src/io (image files)
# -> src/gpu (thin Vulkan layer) -> src/scene, src/render (passes) -> src/app (the `isd` CLI).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ISD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (tests/fuzz), clang only: everything is built with coverage instrumentation and
# ASan + UBSan, the fuzz_* binaries link libFuzzer's main. Use a separate build folder (build-fuzz).
option(ISD_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(ISD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISD_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(ISD_SANITIZE ON)
endif()
if(ISD_SANITIZE)
  # UB is made fatal (no recovery) so a test or a fuzz target fails on it instead of printing on.
  # The vptr check is left out: it needs the RTTI of every polymorphic class it sees, and Debian's
  # static glslang is built without RTTI (linking fails on typeinfo for glslang::TShader).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined)
endif()
# Vulkan structs are value-initialised from their sType alone (`VkFoo info{VK_STRUCTURE_TYPE_FOO}`).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

# The shared assets folder lives beside the checkout; tests skip when it is absent.
get_filename_component(ISD_SHARED_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets" ABSOLUTE)

# ISD_WITH_VULKAN=OFF builds the math core, the file readers and the `isd sh`/`isd stress`
# commands with no Vulkan at all (the math core must stand alone).
option(ISD_WITH_VULKAN "Build the Vulkan renderer" ON)

find_package(OpenEXR REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
if(ISD_WITH_VULKAN)
  find_package(Vulkan REQUIRED)
  find_package(glslang REQUIRED)
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
endif()

# `isd view` (src/view): the interactive window. On by default where GLFW is found; the headless
# commands and their tests never need it.
set(ISD_VIEWER_DEFAULT OFF)
if(ISD_WITH_VULKAN)
  find_package(glfw3 3.3 QUIET)
  if(glfw3_FOUND)
    set(ISD_VIEWER_DEFAULT ON)
  endif()
endif()
option(ISD_WITH_VIEWER "Build the interactive viewer (isd view; needs GLFW)" ${ISD_VIEWER_DEFAULT})
if(ISD_WITH_VIEWER)
  if(NOT ISD_WITH_VULKAN)
    message(FATAL_ERROR "ISD_WITH_VIEWER needs ISD_WITH_VULKAN")
  endif()
  find_package(glfw3 3.3 REQUIRED)
endif()


enable_testing()
add_subdirectory(src/core)
add_subdirectory(src/sh)
add_subdirectory(src/io)
add_subdirectory(src/content)
add_subdirectory(src/scene)
add_subdirectory(src/sh_cli)
if(ISD_WITH_VULKAN)
  add_subdirectory(shaders)
  add_subdirectory(src/gpu)
  add_subdirectory(src/render)
endif()
if(ISD_WITH_VIEWER)
  add_subdirectory(src/view)
endif()
add_subdirectory(src/app)
add_subdirectory(tests)
