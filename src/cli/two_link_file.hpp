/// @file
/// The two-link parameter file (docs/two_link.md#the-tool): `links:` with one entry a link, the rigid upper arm
/// first, the flexible forearm second.
#pragma once

#include <string>
#include <vector>

#include "flexarm/two_link/parameters.hpp"

namespace flexarm::cli {

/// True when `path` names a YAML file whose top level has the key `links` (empty path: false, the paper's arm).
/// @throws Failure as read_parameter_file() does for a missing, unreadable or malformed file.
bool is_two_link_file(const std::string& path);

/// What the file describes: the arm, and the forearm's modal damping ratios (links[2].damping: none, one for every
/// mode, or one a mode), with where they were given.
struct TwoLinkInput {
  two_link::TwoLinkParameters<double> arm;
  std::vector<double> damping;
  std::string damping_where;
};

/// The arm the file describes. @throws Failure naming "file:line: links[k].key" for an unknown, missing, repeated or
/// non-numeric key, a wrong number of links, or a value out of range (with the range).
TwoLinkInput read_two_link_file(const std::string& path);

}  // namespace flexarm::cli
