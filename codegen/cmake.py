"""The CMake package of a generated robot: ``<out>/<robot>/CMakeLists.txt``."""

from __future__ import annotations

DOC = {
    "common": "fk and the controllers' helpers",
    "nn": "neuro-adaptive controller with observer (<p>_ctrl.h)",
    "id": "inverse-dynamics controller",
    "pd": "PD + gravity controller",
    "model": "every other generated function (<p>.h): dynamics, operational-space terms, Jacobians",
}


def cmakelists(robot: str, libraries: dict[str, list[str]], version: str) -> str:
    """CMakeLists.txt with one library target per entry of ``libraries``;
    ``version`` is the package version (nnosc's)."""
    up = robot.upper()
    lines = [
        f"# CMake package of the generated robot '{robot}', written by nnosc. Do not edit.",
        "#",
        "# Targets (static libraries; shared with BUILD_SHARED_LIBS), aliased as nnosc::<target>:",
    ]
    for lib in libraries:
        lines.append(f"#   {robot}_{lib:<8} {DOC[lib].replace('<p>', robot)}")
    lines += [
        f"# {robot}_model and the controllers link {robot}_common (fk); no controller links {robot}_model.",
        f"# Option {up}_FLOAT: casadi_real is float in every target and for their users.",
        f"# Option {up}_MODEL (ON): build and install {robot}_model; OFF for the controllers alone.",
        "#",
        "# Use: add_subdirectory(<this folder>), or cmake --install and then",
        f"# find_package({robot} CONFIG REQUIRED) and target_link_libraries(app nnosc::{robot}_nn).",
        "cmake_minimum_required(VERSION 3.13)",
        f"project({robot} VERSION {version} LANGUAGES C)",
        "",
        "include(GNUInstallDirs)",
        f'option({up}_FLOAT "casadi_real as float" OFF)',
        f'option({up}_MODEL "build and install {robot}_model (15 MB of C for the PUMA)" ON)',
        "",
    ]
    for lib, srcs in libraries.items():
        if lib == "model":
            lines.append(f"if({up}_MODEL)")
        lines.append(f"add_library({robot}_{lib}")
        lines += [f"  {s}" for s in srcs]
        lines.append(")")
        if lib == "model":
            lines.append("endif()")
    names = " ".join(lib for lib in libraries if lib != "model")
    lines += [
        "",
        f"set(_libs {names})",
        f"if({up}_MODEL)",
        "  list(APPEND _libs model)",
        "endif()",
        f"set(_targets)",
        "foreach(lib ${_libs})",
        f"  list(APPEND _targets {robot}_${{lib}})",
        "endforeach()",
        "",
        "foreach(lib ${_libs})",
        f"  set(t {robot}_${{lib}})",
        "  target_include_directories(${t} PUBLIC",
        "    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>",
        f"    $<INSTALL_INTERFACE:${{CMAKE_INSTALL_INCLUDEDIR}}/{robot}>)",
        "  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)",
        f"  if({up}_FLOAT)",
        "    target_compile_definitions(${t} PUBLIC casadi_real=float)",
        "  endif()",
        "  if(NOT WIN32)",
        "    target_link_libraries(${t} PUBLIC m)",
        "  endif()",
        "  add_library(nnosc::${t} ALIAS ${t})",
        "endforeach()",
    ]
    for lib in libraries:
        if lib not in ("common", "model"):
            lines.append(f"target_link_libraries({robot}_{lib} PUBLIC {robot}_common)")
    lines += [
        f"if({up}_MODEL)",
        f"  target_link_libraries({robot}_model PUBLIC {robot}_common)",
        "endif()",
        "",
        "install(TARGETS ${_targets} EXPORT " + f"{robot}Targets",
        "  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}",
        "  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}",
        "  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})",
        f"install(FILES {robot}.h {robot}_ctrl.h DESTINATION ${{CMAKE_INSTALL_INCLUDEDIR}}/{robot})",
        f"install(EXPORT {robot}Targets NAMESPACE nnosc:: FILE {robot}Config.cmake",
        f"  DESTINATION ${{CMAKE_INSTALL_LIBDIR}}/cmake/{robot})",
        "include(CMakePackageConfigHelpers)",
        f"write_basic_package_version_file(${{CMAKE_CURRENT_BINARY_DIR}}/{robot}ConfigVersion.cmake",
        "  COMPATIBILITY SameMinorVersion)",
        f"install(FILES ${{CMAKE_CURRENT_BINARY_DIR}}/{robot}ConfigVersion.cmake",
        f"  DESTINATION ${{CMAKE_INSTALL_LIBDIR}}/cmake/{robot})",
        "",
    ]
    return "\n".join(lines)
