// Exported plan-table headers this flexarm must refuse at compile time (flexarm/embedded/table_format.hpp), each
// with the compiler's message naming the cause; tests/embedded/expect_compile_error.cmake compiles it with
// -DFLEXARM_CASE_format_1 or -DFLEXARM_CASE_other_version and checks the error (-DFLEXARM_CASE_current: compiles).
#include <flexarm/embedded/plan_table.hpp>

// The members before the coefficients, as plan_table_header() writes them, for one mode and one piece.
#define FLEXARM_LEADING_MEMBERS                    \
  1,                   /* pieces */                \
      2,               /* coefficient_count */     \
      false,           /* parity_split */          \
      false,           /* has_tip_angle */         \
      4.0f,            /* peak_torque [N m] */     \
      {{0.0f, 2.0f}},  /* breakpoints [s] */       \
      {{1.0f}},        /* scales [1/s] */          \
      {{1.0f}},        /* stiffness [1/s^2] */     \
      {{0.0f}}         /* friction [1/s] */

#if defined(FLEXARM_CASE_format_1)
// Table format 1, as plan_table_header() wrote it without a format value: the coefficients follow the friction, 14
// rows for one mode (tau, theta_c, y, theta, theta'', y_t, delta_1, delta_1'', then theta_c', tau', y', theta',
// y_t', delta_1').
inline constexpr flexarm::embedded::PlanTable<float, 1, 1, 2> format_1_plan = {
    FLEXARM_LEADING_MEMBERS,
    {{1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}};
#elif defined(FLEXARM_CASE_other_version) || defined(FLEXARM_CASE_current)
// A header that names a format, but not the one this flexarm reads; and the same table of the current format, which
// compiles (so that the two refusals above come from the format alone).
#if defined(FLEXARM_CASE_current)
#define FLEXARM_FORMAT flexarm::embedded::kPlanTableFormat
#else
#define FLEXARM_FORMAT flexarm::embedded::kPlanTableFormat + 1
#endif
inline constexpr flexarm::embedded::PlanTable<float, 1, 1, 2> other_version_plan = {
    FLEXARM_LEADING_MEMBERS,
    flexarm::embedded::TableFormatVersion<FLEXARM_FORMAT>{},  // format
    {{1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}};
#endif
