// Every member of the two-link model and plan compiles for long double too (the core's scalar types). Apart from the
// batched test files: an explicit instantiation belongs at global scope.
#include <flexarm/two_link/two_link.hpp>

template class flexarm::two_link::TwoLinkModel<long double>;
template class flexarm::two_link::TwoLinkPlan<long double>;
