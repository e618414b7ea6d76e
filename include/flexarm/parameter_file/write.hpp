/// @file
/// The writer: a parameter file's text that read() gives back value for value (every number at full precision).
#pragma once

#include <string>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/parameter_file/parameters.hpp"

namespace flexarm::parameter_file {

/// One key's line: its numbers and a comment after them (none when empty).
struct Line {
  std::string key;
  std::vector<double> values;
  std::string comment;
};

/// A file as written: comment lines, the keys' lines in this order, more comment lines. A comment line is written
/// "# " + the text.
struct Document {
  std::vector<std::string> header;
  std::vector<Line> lines;
  std::vector<std::string> footer;
};

/// The YAML text: a list key's numbers as [a, b, c], a scalar key's as one number, each in its shortest form that
/// reads back as the same double (.inf, -.inf and .nan for the non-finite).
/// @throws InvalidInput for an unknown key, a key twice, a scalar key without exactly one number or an empty list.
std::string write(const Document& document);

/// The parameters' text, the keys in the order of keys().
/// @throws InvalidInput as write(const Document&).
std::string write(const Parameters& parameters);

/// The keys of a physical arm: the six of Sect. II, rotor_inertia and joint_stiffness for an elastic joint
/// (a finite joint_stiffness, or a rotor inertia that is not 0), and those of the joint's friction that are not at
/// their defaults (docs/friction.md; none for a joint without friction).
Parameters parameters_of(const ArmData<double>& arm);

/// The keys of an identified model: total_inertia, frequencies_hz (omega_i / 2 pi), input_gains, tip_gains when
/// the model has them, damping, and the friction keys as for an arm.
/// @throws InvalidInput (field "hub_gains") for a model behind an elastic joint, whose hub gains no key holds:
///         write its arm instead.
Parameters parameters_of(const ModalModel<double>& model);

}  // namespace flexarm::parameter_file
