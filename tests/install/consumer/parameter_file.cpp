// A downstream program built against the installed flexarm::parameter_file: the paper's arm written, read back and
// turned into its modal model.
#include <flexarm/parameter_file/parameter_file.hpp>

#include <cstdio>

int main() {
  namespace file = flexarm::parameter_file;
  const std::string text = file::write(file::parameters_of(flexarm::paper_arm<double>().data()));
  const file::ArmModel model = file::arm_model(file::parse(text, "paper_arm.yaml"), 3);
  std::printf("parameter file: f1 = %.4f Hz\n", model.modal().frequencies()(0) / (2 * 3.14159265358979323846));
  return 0;
}
