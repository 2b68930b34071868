# Writes OUT: #define TESTBED_GIT_REVISION "<short hash>[-dirty]" for the
# checkout at SOURCE_DIR ("unknown" outside one), rewriting the file only
# when the text changes so that a build without a new commit compiles
# nothing. Run on every build (runner/CMakeLists.txt).
set(revision "unknown")
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(NOT failed AND hash)
  set(revision ${hash})
  execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    set(revision "${revision}-dirty")
  endif()
endif()
set(text "#pragma once\n#define TESTBED_GIT_REVISION \"${revision}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
