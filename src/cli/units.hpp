/// @file
/// The tool's units: angles in degrees on the command line and frequencies in Hz in parameter files and tables;
/// radians and rad/s everywhere inside.
#pragma once

namespace flexarm::cli {

constexpr double kDegree = 0.017453292519943295769236907684886;  ///< pi / 180 [rad/deg]
constexpr double kTwoPi = 6.283185307179586476925286766559;      ///< 2 pi [(rad/s)/Hz]

}  // namespace flexarm::cli
