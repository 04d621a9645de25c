/// @file
/// @brief The library's version. The one place it is written: CMakeLists.txt reads it from here,
/// so the headers need no generated file and work with `-I include` alone.
#pragma once

#define UNICYCLE_CONTROL_VERSION_MAJOR 0  ///< incompatible API changes
#define UNICYCLE_CONTROL_VERSION_MINOR 2  ///< added functionality
#define UNICYCLE_CONTROL_VERSION_PATCH 0  ///< fixes
/// @brief "MAJOR.MINOR.PATCH"
#define UNICYCLE_CONTROL_VERSION_STRING "0.2.0"
