/// @file
/// The two-link parameter file (docs/two_link.md#the-tool): `links:` with one entry a link, the rigid upper arm
/// first, the flexible forearm second.
#pragma once

#include <string>
#include <vector>

#include "flexarm/two_link/parameters.hpp"

namespace flexarm::parameter_file {

/// True when `path` names a YAML file whose top level has the key `links` (empty path: false).
/// @throws InvalidInput as read() does for a missing, unreadable or malformed file.
bool is_two_link_file(const std::string& path);

/// What the file describes: the arm, and the forearm's modal damping ratios (links[2].damping: none, one for every
/// mode, or one a mode), with where they were given.
struct TwoLinkInput {
  two_link::TwoLinkParameters<double> arm;
  std::vector<double> damping;
  std::string damping_where;
};

/// The arm the file describes. @throws InvalidInput naming "file:line: links[k].key" for an unknown, missing,
/// repeated or non-numeric key, a wrong number of links, or a value out of range (with the range); field() is
/// "links[k].key", or the file's path when the file itself is at fault.
TwoLinkInput read_two_link(const std::string& path);

/// The YAML text of a two-link file that read_two_link() gives back: every key of both links, and the forearm's
/// damping when there is any.
std::string write_two_link(const two_link::TwoLinkParameters<double>& arm, const std::vector<double>& damping = {});

}  // namespace flexarm::parameter_file
