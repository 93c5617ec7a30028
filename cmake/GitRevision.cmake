# Run at build time (not configure time), so the binary names the commit it was built from:
#   cmake -DSOURCE_DIR=... -DINPUT=version.h.in -DOUTPUT=.../version.h -DPROJECT_VERSION=x.y.z -P GitRevision.cmake
# configure_file rewrites OUTPUT only when its content changes, so nothing recompiles otherwise.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE IAT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT IAT_GIT_REVISION)
  set(IAT_GIT_REVISION "unknown")
endif()
execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE IAT_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(IAT_GIT_DIRTY)
  string(APPEND IAT_GIT_REVISION "-dirty")
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
