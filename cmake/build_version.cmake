# SPDX-License-Identifier: Apache-2.0
# Writes OUTPUT, the header that names this build of rvr (app/cli/version.cpp reads it):
#   RVR_VERSION       VERSION, the project's version (project(VERSION) in CMakeLists.txt)
#   RVR_GIT_DESCRIBE  `git describe --always --dirty` of SOURCE_DIR, or "unknown" where
#                     SOURCE_DIR is not the top of a git work tree (an unpacked tarball)
# Run by CMake at configure time and again at every build (app/cli/CMakeLists.txt), so the
# describe follows commits and edits; OUTPUT is rewritten only when its text changes, so an
# unchanged tree recompiles nothing. GIT_EXECUTABLE may be empty (no git installed).
cmake_minimum_required(VERSION 3.25)

set(describe "unknown")
if(GIT_EXECUTABLE)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --show-toplevel
                  OUTPUT_VARIABLE top RESULT_VARIABLE top_status
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  # A tree inside some other repository is not a checkout of rvr: its describe would be theirs.
  if(top_status EQUAL 0)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${SOURCE_DIR}" source)
  endif()
  if(top_status EQUAL 0 AND top STREQUAL source)
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" describe --always --dirty
                    OUTPUT_VARIABLE text RESULT_VARIABLE status
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(status EQUAL 0 AND NOT text STREQUAL "")
      set(describe "${text}")
    endif()
  endif()
endif()

string(CONCAT content "// Written by cmake/build_version.cmake: do not edit.\n"
                      "#define RVR_VERSION \"${VERSION}\"\n"
                      "#define RVR_GIT_DESCRIBE \"${describe}\"\n")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUTPUT}" "${content}")
endif()
