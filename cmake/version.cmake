# Writes generated/version.hpp with the project version and the source's git SHA; the file is
# only touched when its content changes, so an unchanged tree does not rebuild.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE SPHWALL_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR SPHWALL_GIT_SHA STREQUAL "")
  set(SPHWALL_GIT_SHA "unknown")
endif()
execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE dirty ERROR_QUIET)
if(NOT dirty STREQUAL "")
  set(SPHWALL_GIT_SHA "${SPHWALL_GIT_SHA}-dirty")
endif()
configure_file(${SOURCE_DIR}/src/version.hpp.in ${BINARY_DIR}/generated/version.hpp.tmp @ONLY)
file(COPY_FILE ${BINARY_DIR}/generated/version.hpp.tmp ${BINARY_DIR}/generated/version.hpp
     ONLY_IF_DIFFERENT)
