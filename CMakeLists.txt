# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(rvr VERSION 0.1.0 LANGUAGES CXX)

# rvr: the same triangle scene rendered by ray casting and by rasterization.
# One library per folder (common, raycast, raster, gl where OSMesa is found), the `rvr` command (app/),
# GoogleTest suites (tests/) and Google Benchmark suites (bench/).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RVR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RVR_TSAN "Build with ThreadSanitizer" OFF)
option(RVR_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only; ASan + UBSan)" OFF)
# Tests and benchmarks are for rvr's own build: a project that adds rvr as a subdirectory
# gets the command and the libraries without GoogleTest or Google Benchmark.
option(BUILD_TESTING "Build the GoogleTest suites in tests/" ${PROJECT_IS_TOP_LEVEL})
option(RVR_BUILD_BENCHMARKS "Build the Google Benchmark suites in bench/" ${PROJECT_IS_TOP_LEVEL})
option(RVR_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
if((RVR_SANITIZE AND RVR_TSAN) OR (RVR_FUZZ AND RVR_TSAN))
  message(FATAL_ERROR "ThreadSanitizer (RVR_TSAN) cannot be combined with AddressSanitizer")
endif()
if(RVR_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RVR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_compile_options(-Wall -Wextra)
# GCC 12 warns falsely about `"text" + std::string` at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# Clang before 19 leaves C++14's sized deallocation off by default (common/frame/frame.h's
# allocator calls it).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-fsized-deallocation)
endif()
# No fused multiply-add contraction: scalar and SIMD paths must round alike so that
# every raster variant gives bit-identical output.
add_compile_options(-ffp-contract=off)
# sqrt sets no errno, so the compiler may turn lane loops of square roots into vector ones
# (common/shading/shade_batch.cpp); results are unchanged: IEEE square roots round alike either way.
add_compile_options(-fno-math-errno)
if(RVR_NATIVE)
  add_compile_options(-march=native)
endif()
# The sanitizer builds optimise a little: at -O0 under ASan the brute-force ray caster's
# agreement tests ran past CTest's 600 s limit; -O1 keeps the stacks readable and the
# assertions (Debug keeps NDEBUG unset).
if(RVR_SANITIZE OR RVR_TSAN OR RVR_FUZZ)
  add_compile_options(-O1 -fno-omit-frame-pointer)
endif()
if(RVR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RVR_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
if(RVR_FUZZ)
  # Every library gets libFuzzer's coverage hooks; only the targets link its main().
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 even without OpenCV installed;
# keep only the include folders that exist.
foreach(_property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_folders OpenImageIO::OpenImageIO ${_property})
  set(_existing "")
  foreach(_folder IN LISTS _folders)
    if(EXISTS "${_folder}")
      list(APPEND _existing "${_folder}")
    endif()
  endforeach()
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_property} "${_existing}")
endforeach()
find_package(tinyobjloader REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
if(RVR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(Threads REQUIRED)
# The teaching views' text (app/viz/font.h): FreeType (libfreetype-dev) and DejaVu Sans
# (fonts-dejavu-core), found at its Debian path unless RVR_FONT names another TrueType file.
find_package(Freetype REQUIRED)
set(RVR_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "the TrueType font the teaching views draw their text in")
if(NOT EXISTS "${RVR_FONT}")
  message(FATAL_ERROR "RVR_FONT: ${RVR_FONT} does not exist: install fonts-dejavu-core "
                      "(scripts/setup.sh), or configure with -DRVR_FONT=/path/to/a/font.ttf")
endif()
# Optional: OSMesa (libosmesa6-dev) for gl/, the gl:llvmpipe renderer. Without it gl/ is left
# out, and with it its tests and bench_llvmpipe; everything else builds the same.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND AND EXISTS "${OSMESA_INCLUDEDIR}/GL/glext.h")
  set(RVR_WITH_GL ON)
else()
  set(RVR_WITH_GL OFF)
  message(STATUS "gl/ left out: OSMesa (libosmesa6-dev, with GL/glext.h) not found; "
                 "no gl:llvmpipe renderer, its tests or bench_llvmpipe")
endif()

# Where `cmake --install` puts the command (bin/) and its data (share/rvr/: the sweeps, the
# report's scripts, the scene files); an installed rvr finds its data from its own path.
include(GNUInstallDirs)
set(RVR_INSTALLED_DATA_DIR "${CMAKE_INSTALL_DATADIR}/rvr")

# rvr_declare_room(FOLDER TARGET [USES folder...]): FOLDER (common/scene, app/cli) is a room
# built as TARGET that uses only the rooms of its own top folder named in USES (and the rooms
# those use). Kept in the global property RVR_ROOMS as "FOLDER=TARGET:used,used" for
# tests/layering, which checks includes and symbols against it.
function(rvr_declare_room folder target)
  cmake_parse_arguments(ARG "" "" "USES" ${ARGN})
  list(JOIN ARG_USES "," _uses)
  set_property(GLOBAL APPEND PROPERTY RVR_ROOMS "${folder}=${target}:${_uses}")
endfunction()

add_subdirectory(common)
add_subdirectory(raycast)
add_subdirectory(raster)
if(RVR_WITH_GL)
  add_subdirectory(gl)
endif()
add_subdirectory(app)
if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RVR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

install(TARGETS rvr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES bench/sweep.json bench/lecture_sweep.json DESTINATION ${RVR_INSTALLED_DATA_DIR}/bench)
install(DIRECTORY bench/report/ DESTINATION ${RVR_INSTALLED_DATA_DIR}/bench/report
        FILES_MATCHING PATTERN "*.py" PATTERN "*.sh" PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY scenes/ DESTINATION ${RVR_INSTALLED_DATA_DIR}/scenes)
