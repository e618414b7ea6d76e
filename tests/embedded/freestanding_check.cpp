// Compile-only: the plan tables (polynomial pieces, held torque) build as freestanding code without exceptions or RTTI, and float code never
// promotes to double (-Wdouble-promotion). Every member is instantiated, in float and in double.
#include <flexarm/embedded/plan_table.hpp>

template struct flexarm::embedded::PlanTable<float, 3, 1, 20>;
template struct flexarm::embedded::PlanTable<double, 3, 1, 20>;
template struct flexarm::embedded::PlanTable<float, 10, 7, 48>;

#include <flexarm/embedded/held_torque_table.hpp>

template struct flexarm::embedded::HeldTorqueTable<float, 3, 2000, 8>;
template struct flexarm::embedded::HeldTorqueTable<double, 3, 2000, 8>;
