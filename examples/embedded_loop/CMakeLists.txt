# embedded_loop: the generated neuro-adaptive controller of the PUMA 560 at
# 1 kHz against a simulated arm (see main.c for building and running).
cmake_minimum_required(VERSION 3.13)
project(nnosc_embedded_loop LANGUAGES C)

set(NNOSC_PUMA560_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../generated/puma560"
    CACHE PATH "generated puma560 folder (nnosc generate)")

# The generated package, out of tree (so a binary dir is needed). EXCLUDE_FROM_ALL:
# only the targets linked below are built, not the 15 MB puma560_model.
add_subdirectory("${NNOSC_PUMA560_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/puma560" EXCLUDE_FROM_ALL)

# The simulated arm: the generated fd and fk compiled in double always, their
# symbols private (plant.c), so the controller may be float (-DPUMA560_FLOAT=ON).
# It links none of the puma560 targets, so it never sees casadi_real=float.
add_library(embedded_loop_plant STATIC plant.c plant_fk.c)
target_include_directories(embedded_loop_plant PRIVATE "${NNOSC_PUMA560_DIR}"
                           INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(embedded_loop_plant PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
if(NOT WIN32)
  target_link_libraries(embedded_loop_plant PUBLIC m)
endif()

add_executable(embedded_loop main.c)
set_target_properties(embedded_loop PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(embedded_loop PRIVATE nnosc::puma560_nn embedded_loop_plant)
