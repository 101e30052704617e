# Writes OUT, a header defining REGOLITH_BUILD_VERSION as `git describe --always --dirty --tags`
# of SRC, at every build, and touches it only when the text changes (so only the file that
# includes it recompiles). The version is the tree's at build time, not when the binary runs.
execute_process(COMMAND git -C "${SRC}" describe --always --dirty --tags
                OUTPUT_VARIABLE version RESULT_VARIABLE status OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT status EQUAL 0 OR version STREQUAL "")
  set(version "unknown (no git checkout at ${SRC})")
endif()
set(text "#pragma once\n// Written at build time by cmake/WriteVersion.cmake.\n#define REGOLITH_BUILD_VERSION \"${version}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
