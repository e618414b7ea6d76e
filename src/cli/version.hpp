/// @file
/// The tool's version, as `flexarm --version` and the JSON documents give it: the project's, set by CMake.
#pragma once

#ifndef FLEXARM_VERSION
#define FLEXARM_VERSION "unknown"  // built without src/cli/CMakeLists.txt
#endif
