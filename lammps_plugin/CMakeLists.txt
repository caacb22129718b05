# SPDX-License-Identifier: GPL-2.0-only
#
# icecspm LAMMPS plugin: one MODULE library `icecspmplugin.so` holding every style.
#
# Built against the headers of the PyPI wheel lammps[mpi]==2025.7.22.4.0 and the mpi.h of
# the mpich wheel it depends on, both located from Python (NOT find_package(LAMMPS): the
# wheel's LAMMPSConfig.cmake pulls in whatever MPI FindMPI finds and points at the wrong
# prefix; see docs/dev/packaging.md).  Neither MPI nor liblammps is linked: their symbols are
# resolved at dlopen() time from the host process (lmp or lammps.lammps(), which load
# liblammps with RTLD_GLOBAL).
#
# Normally configured by scikit-build-core (pip install .); it can also be configured by hand:
#   cmake -S lammps_plugin -B build/dev -DPython_EXECUTABLE=.venv/bin/python
#   cmake --build build/dev
cmake_minimum_required(VERSION 3.20)
project(icecspm_plugin LANGUAGES CXX)

option(ICECSPM_PORTABLE "Build without -march=native (for wheels run on other machines)" OFF)
option(ICECSPM_WERROR "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ---- locate the wheel's LAMMPS headers and the mpich wheel's mpi.h from Python ------------
# scikit-build-core passes Python_EXECUTABLE (the build environment's interpreter).
find_package(Python COMPONENTS Interpreter REQUIRED)

# find_spec() does not execute lammps/__init__.py (which would run every lammps.plugins entry
# point); importlib.metadata works inside pip's isolated build overlay.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
"import importlib.util, importlib.metadata as md, os, sys
spec = importlib.util.find_spec('lammps')
if spec is None or spec.origin is None:
    sys.exit('icecspm: the lammps Python package (lammps[mpi]==2025.7.22.4.0) is not installed in ' + sys.executable)
inc = os.path.join(os.path.dirname(spec.origin), 'include', 'lammps')
if not os.path.isfile(os.path.join(inc, 'lammps.h')):
    sys.exit('icecspm: no lammps.h in ' + inc)
try:
    mpih = [f for f in md.files('mpich') if f.name == 'mpi.h']
except md.PackageNotFoundError:
    sys.exit('icecspm: the mpich wheel (lammps[mpi] extra) is not installed in ' + sys.executable)
if not mpih:
    sys.exit('icecspm: the mpich wheel lists no mpi.h')
mpidir = os.path.dirname(os.path.realpath(str(mpih[0].locate())))
ver = md.version('lammps')
print(inc, mpidir, ver, sep=';', end='')"
  OUTPUT_VARIABLE _icecspm_py_out
  RESULT_VARIABLE _icecspm_py_rc
  ERROR_VARIABLE _icecspm_py_err
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _icecspm_py_rc EQUAL 0)
  message(FATAL_ERROR "Could not locate the LAMMPS wheel headers / mpi.h with ${Python_EXECUTABLE}:\n${_icecspm_py_err}")
endif()
list(GET _icecspm_py_out 0 ICECSPM_LAMMPS_INCLUDE_DIR)
list(GET _icecspm_py_out 1 ICECSPM_MPI_INCLUDE_DIR)
list(GET _icecspm_py_out 2 ICECSPM_LAMMPS_DIST_VERSION)
if(NOT EXISTS "${ICECSPM_MPI_INCLUDE_DIR}/mpi.h")
  message(FATAL_ERROR "mpi.h not found in ${ICECSPM_MPI_INCLUDE_DIR}")
endif()

# LAMMPS version strings.  The wheel's distribution version is YYYY.M.D.UPDATE.POST
# (2025.7.22.4.0); lmp->version is the date as "22 Jul 2025" and lammps.version() /
# lmp->num_ver the integer 20250722.
string(REPLACE "." ";" _v "${ICECSPM_LAMMPS_DIST_VERSION}")
list(GET _v 0 _y)
list(GET _v 1 _m)
list(GET _v 2 _d)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
math(EXPR _mi "${_m} - 1")
list(GET _months ${_mi} _mname)
math(EXPR _dd "${_d}")  # drop any leading zero, as LAMMPS does
set(ICECSPM_LAMMPS_VERSION "${_dd} ${_mname} ${_y}")
math(EXPR ICECSPM_LAMMPS_VERSION_NUM "${_y} * 10000 + ${_m} * 100 + ${_d}")
message(STATUS "icecspm: LAMMPS headers  ${ICECSPM_LAMMPS_INCLUDE_DIR}")
message(STATUS "icecspm: mpi.h           ${ICECSPM_MPI_INCLUDE_DIR}")
message(STATUS "icecspm: LAMMPS version  \"${ICECSPM_LAMMPS_VERSION}\" (${ICECSPM_LAMMPS_VERSION_NUM}, wheel ${ICECSPM_LAMMPS_DIST_VERSION})")

# ---- the plugin --------------------------------------------------------------------------
# Every lammps_plugin/src/*.cpp goes into the one DSO; header-only maths (*.h) is included
# from those.  CONFIGURE_DEPENDS re-globs on each build, so new files need no re-configure.
file(GLOB ICECSPM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
if(NOT ICECSPM_SOURCES)
  message(FATAL_ERROR "no C++ sources in ${CMAKE_CURRENT_SOURCE_DIR}/src")
endif()

add_library(icecspmplugin MODULE ${ICECSPM_SOURCES})
set_target_properties(icecspmplugin PROPERTIES
  PREFIX ""
  SUFFIX ".so"                       # LAMMPS auto-loads files matching *plugin.so, also on macOS
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  CXX_VISIBILITY_PRESET hidden       # export only lammpsplugin_init (visibility("default"))
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(icecspmplugin PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/src"
  "${ICECSPM_LAMMPS_INCLUDE_DIR}"
  "${ICECSPM_MPI_INCLUDE_DIR}")
target_compile_definitions(icecspmplugin PRIVATE
  LAMMPS_SMALLBIG
  ICECSPM_LAMMPS_VERSION="${ICECSPM_LAMMPS_VERSION}"
  ICECSPM_LAMMPS_VERSION_NUM=${ICECSPM_LAMMPS_VERSION_NUM})
# -O3 for every build type except Debug (CMake's Release default is -O3 already).
# -fno-math-errno: the code never reads errno, and without it sqrt cannot be vectorised
# (glibc must set errno for a negative argument); it changes no computed value.
target_compile_options(icecspmplugin PRIVATE
  $<$<NOT:$<CONFIG:Debug>>:-O3>
  -fno-math-errno
  -Wall -Wextra
  $<$<BOOL:${ICECSPM_WERROR}>:-Werror>)
if(NOT ICECSPM_PORTABLE)
  target_compile_options(icecspmplugin PRIVATE -march=native)
endif()
# No -fopenmp: the lammps wheel bundles its own (mangled) libgomp.
if(APPLE)
  target_link_options(icecspmplugin PRIVATE "-Wl,-undefined,dynamic_lookup")
endif()

# ---- build metadata for Python (icecspm/_build_info.py) ------------------------------------
if(ICECSPM_PORTABLE)
  set(ICECSPM_PORTABLE_PY True)
else()
  set(ICECSPM_PORTABLE_PY False)
endif()
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/build_info.py.in"
               "${CMAKE_CURRENT_BINARY_DIR}/_build_info.py" @ONLY)

# Install layout inside the wheel (scikit-build-core's install prefix = site-packages).
# Without scikit-build-core (plain cmake), install into the prefix given to cmake --install.
install(TARGETS icecspmplugin LIBRARY DESTINATION icecspm/plugins)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/_build_info.py" DESTINATION icecspm)
