# package.pkg_config: runs package/pkg_config/Makefile's `check` in a fresh WORK_DIR with
# PKG_CONFIG_PATH at the scratch install made by package.install.
#   cmake -DMAKE=<make> -DPKG_CONFIG=<pkg-config> -DPKG_CONFIG_PATH=<dir> -DMAKEFILE=<Makefile>
#         -DSRCDIR=<dir of main.cpp> -DWORK_DIR=<dir> -DCXX=<compiler> -DSTD=<-std=...>
#         -DCXXFLAGS=<list> -P run.cmake
# covers: REQ-PKG-1, REQ-PKG-2
foreach(_tool MAKE PKG_CONFIG)
  if(NOT ${_tool} OR ${_tool} MATCHES "-NOTFOUND$")
    message(FATAL_ERROR "package.pkg_config needs ${_tool} (Debian packages make and pkgconf: "
      "tools/install-deps.sh), none was found when the build was configured")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(ENV{PKG_CONFIG_PATH} "${PKG_CONFIG_PATH}")
string(REPLACE ";" " " CXXFLAGS "${CXXFLAGS}")
execute_process(COMMAND "${MAKE}" -C "${WORK_DIR}" -f "${MAKEFILE}" "PKG_CONFIG=${PKG_CONFIG}" "SRCDIR=${SRCDIR}"
    "CXX=${CXX}" "STD=${STD}" "CXXFLAGS=${CXXFLAGS}" check
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "the pkg-config consumer failed (make exit status ${_rc})")
endif()
