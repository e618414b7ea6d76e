// The library templates the tool uses, instantiated here once (see instantiations.hpp).
#include "instantiations.hpp"

template class flexarm::Plan<double>;
template class flexarm::BeamModes<double>;
template class flexarm::ModalModel<double>;
