# Builds nnosc-bridge against the Pinocchio and CasADi wheels of the build
# environment. Run by scikit-build-core during `pip install .`.
cmake_minimum_required(VERSION 3.20)
project(nnosc_bridge LANGUAGES CXX)

find_package(Python COMPONENTS Interpreter REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import importlib.util as u, os; s = u.find_spec('casadi').submodule_search_locations[0]; print(s + ';' + os.path.join(os.path.dirname(s), 'cmeel.prefix'))"
  OUTPUT_VARIABLE NNOSC_WHEEL_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE
  COMMAND_ERROR_IS_FATAL ANY)
list(APPEND CMAKE_PREFIX_PATH ${NNOSC_WHEEL_PREFIXES})

find_package(casadi CONFIG REQUIRED)
find_package(pinocchio CONFIG REQUIRED)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_executable(nnosc-bridge codegen/bridge/nnosc_bridge.cpp)
target_compile_features(nnosc-bridge PRIVATE cxx_std_17)
# -O1: the bridge runs once per generation; -O3 only doubles its build time.
target_compile_options(nnosc-bridge PRIVATE -O1)
target_link_libraries(nnosc-bridge PRIVATE pinocchio::pinocchio casadi::casadi)
# The libraries are found at run time next to the installed wheels.
set_target_properties(nnosc-bridge PROPERTIES
  INSTALL_RPATH "$ORIGIN/../../casadi;$ORIGIN/../../cmeel.prefix/lib"
  BUILD_WITH_INSTALL_RPATH OFF)
install(TARGETS nnosc-bridge RUNTIME DESTINATION nnosc/bin)
