// Compile-only: the plan table builds as freestanding code without exceptions or RTTI, and float code never
// promotes to double (-Wdouble-promotion). Every member is instantiated, in float and in double.
#include <flexarm/embedded/plan_table.hpp>

template struct flexarm::embedded::PlanTable<float, 3, 1, 20>;
template struct flexarm::embedded::PlanTable<double, 3, 1, 20>;
template struct flexarm::embedded::PlanTable<float, 10, 7, 48>;
