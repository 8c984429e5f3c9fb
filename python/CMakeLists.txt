# The Python module `triflock` (docs/python.md): pybind11 and numpy from Debian
# (python3-pybind11, python3-numpy, python3-dev). Optional: without pybind11 it is
# skipped with a message and the C++ build is unchanged.
#
# The package is laid out in the build tree, ${CMAKE_BINARY_DIR}/python/triflock/
# (the compiled _triflock module next to the pure-Python files), where
# tools/quickstart.sh points Python at it with a .pth file.

# Debian's interpreter, whose numpy and pytest the quick start installs (a pyenv or
# conda python3 first on PATH sees neither); -DPYTHON_EXECUTABLE=... picks another
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python interpreter the module is built for")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "triflock Python module: skipped (pybind11 not found; apt-get install python3-pybind11 "
                 "python3-numpy python3-dev, as tools/quickstart.sh does)")
  return()
endif()
message(STATUS "triflock Python module: pybind11 ${pybind11_VERSION}, ${PYTHON_EXECUTABLE}")

# A module is a shared object: its libraries must be position-independent, which the
# command line's are not (Debian builds executables as PIE). Rather than change how the
# triflock binary is compiled, the module gets its own position-independent copies of the
# libraries, built from the same sources with the same options.
add_library(triflock_core_pic STATIC ${TRIFLOCK_CORE_SOURCES})
target_include_directories(triflock_core_pic PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(triflock_core_pic PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno
                       -ffp-contract=off)

add_library(triflock_sim_pic STATIC ${TRIFLOCK_SIM_SOURCES})
target_link_libraries(triflock_sim_pic PUBLIC triflock_core_pic Threads::Threads)
target_compile_options(triflock_sim_pic PRIVATE ${TRIFLOCK_WARNINGS})

add_library(triflock_scenario_pic STATIC ${TRIFLOCK_SCENARIO_SOURCES})
target_link_libraries(triflock_scenario_pic PUBLIC triflock_sim_pic PRIVATE yaml-cpp fmt::fmt)
target_compile_options(triflock_scenario_pic PRIVATE ${TRIFLOCK_WARNINGS})

add_library(triflock_io_pic STATIC ${TRIFLOCK_IO_SOURCES} ${TRIFLOCK_REPORT_SOURCES})
target_link_libraries(triflock_io_pic PUBLIC triflock_sim_pic nlohmann_json::nlohmann_json
                      PRIVATE triflock_scenario_pic fmt::fmt HDF5::HDF5)
target_compile_options(triflock_io_pic PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${TRIFLOCK_WARNINGS}>)
add_dependencies(triflock_io_pic triflock_io)  # the report template, when the build makes it

set_target_properties(triflock_core_pic triflock_sim_pic triflock_scenario_pic triflock_io_pic
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB TRIFLOCK_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_triflock ${TRIFLOCK_PYTHON_SOURCES})
target_link_libraries(_triflock PRIVATE triflock_io_pic triflock_scenario_pic triflock_sim_pic fmt::fmt)
target_compile_options(_triflock PRIVATE ${TRIFLOCK_WARNINGS})
# sweep() flies each run with the command line, as `triflock sweep` does
target_compile_definitions(_triflock PRIVATE TRIFLOCK_BINARY="$<TARGET_FILE:triflock>")
add_dependencies(_triflock triflock)
set(TRIFLOCK_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/triflock)
set_target_properties(_triflock PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TRIFLOCK_PYTHON_PACKAGE})

# the pure-Python part of the package, copied next to the module (again whenever one changes)
file(GLOB TRIFLOCK_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/triflock/*.py)
foreach(file ${TRIFLOCK_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${TRIFLOCK_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()
set(TRIFLOCK_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(TRIFLOCK_PYTHON_EXECUTABLE ${PYTHON_EXECUTABLE} PARENT_SCOPE)
