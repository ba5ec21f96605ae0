# CMake package of the generated robot 'puma560', written by nnosc. Do not edit.
#
# Targets (static libraries; shared with BUILD_SHARED_LIBS), aliased as nnosc::<target>:
#   puma560_common   fk and the controllers' helpers
#   puma560_nn       neuro-adaptive controller with observer (puma560_ctrl.h)
#   puma560_id       inverse-dynamics controller
#   puma560_pd       PD + gravity controller
#   puma560_model    every other generated function (puma560.h): dynamics, operational-space terms, Jacobians
# puma560_model and the controllers link puma560_common (fk); no controller links puma560_model.
# Option PUMA560_FLOAT: casadi_real is float in every target and for their users.
# Option PUMA560_MODEL (ON): build and install puma560_model; OFF for the controllers alone.
#
# Use: add_subdirectory(<this folder>), or cmake --install and then
# find_package(puma560 CONFIG REQUIRED) and target_link_libraries(app nnosc::puma560_nn).
cmake_minimum_required(VERSION 3.13)
project(puma560 VERSION 0.1.0 LANGUAGES C)

include(GNUInstallDirs)
option(PUMA560_FLOAT "casadi_real as float" OFF)
option(PUMA560_MODEL "build and install puma560_model (15 MB of C for the PUMA)" ON)

add_library(puma560_common
  puma560_fk.c
  puma560_ctrl_util.c
)
add_library(puma560_nn
  puma560_nn_ctrl.c
  puma560_nn_signals.c
)
add_library(puma560_id
  puma560_id_ctrl.c
  puma560_id_control.c
)
add_library(puma560_pd
  puma560_pd_ctrl.c
  puma560_pd_control.c
)
if(PUMA560_MODEL)
add_library(puma560_model
  puma560_Bx.c
  puma560_Bx_basic.c
  puma560_Bx_basic_jac_q.c
  puma560_Bx_basic_jac_xd.c
  puma560_Bx_jac_q.c
  puma560_Bx_jac_xd.c
  puma560_C.c
  puma560_C_jac_q.c
  puma560_C_jac_qd.c
  puma560_J.c
  puma560_J_basic.c
  puma560_J_basic_jac_q.c
  puma560_J_jac_q.c
  puma560_Jdot.c
  puma560_Jdot_basic.c
  puma560_Jdot_basic_jac_q.c
  puma560_Jdot_basic_jac_qd.c
  puma560_Jdot_jac_q.c
  puma560_Jdot_jac_qd.c
  puma560_Jdot_qd.c
  puma560_Jdot_qd_basic.c
  puma560_Jdot_qd_basic_jac_q.c
  puma560_Jdot_qd_basic_jac_qd.c
  puma560_Jdot_qd_jac_q.c
  puma560_Jdot_qd_jac_qd.c
  puma560_M.c
  puma560_M_jac_q.c
  puma560_Mx.c
  puma560_Mx_basic.c
  puma560_Mx_basic_jac_q.c
  puma560_Mx_jac_q.c
  puma560_fd.c
  puma560_fd_jac_q.c
  puma560_fd_jac_qd.c
  puma560_fd_jac_tau.c
  puma560_fk_jac_q.c
  puma560_friction.c
  puma560_friction_jac_qd.c
  puma560_fx.c
  puma560_fx_basic.c
  puma560_fx_basic_jac_q.c
  puma560_fx_basic_jac_qd.c
  puma560_fx_jac_q.c
  puma560_fx_jac_qd.c
  puma560_g.c
  puma560_g_jac_q.c
  puma560_gx.c
  puma560_gx_basic.c
  puma560_gx_basic_jac_q.c
  puma560_gx_jac_q.c
  puma560_id_control_jac_int_e.c
  puma560_id_control_jac_xd_est.c
  puma560_nn_control.c
  puma560_nn_control_jac_obs.c
  puma560_nn_control_jac_w.c
  puma560_nn_observer.c
  puma560_nn_observer_jac_obs.c
  puma560_nn_tuning.c
  puma560_nn_tuning_jac_obs.c
  puma560_pd_control_jac_xd_est.c
  puma560_pose.c
  puma560_pose_jac_q.c
)
endif()

set(_libs common nn id pd)
if(PUMA560_MODEL)
  list(APPEND _libs model)
endif()
set(_targets)
foreach(lib ${_libs})
  list(APPEND _targets puma560_${lib})
endforeach()

foreach(lib ${_libs})
  set(t puma560_${lib})
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/puma560>)
  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  if(PUMA560_FLOAT)
    target_compile_definitions(${t} PUBLIC casadi_real=float)
  endif()
  if(NOT WIN32)
    target_link_libraries(${t} PUBLIC m)
  endif()
  add_library(nnosc::${t} ALIAS ${t})
endforeach()
target_link_libraries(puma560_nn PUBLIC puma560_common)
target_link_libraries(puma560_id PUBLIC puma560_common)
target_link_libraries(puma560_pd PUBLIC puma560_common)
if(PUMA560_MODEL)
  target_link_libraries(puma560_model PUBLIC puma560_common)
endif()

install(TARGETS ${_targets} EXPORT puma560Targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES puma560.h puma560_ctrl.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/puma560)
install(EXPORT puma560Targets NAMESPACE nnosc:: FILE puma560Config.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/puma560)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/puma560ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/puma560ConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/puma560)
