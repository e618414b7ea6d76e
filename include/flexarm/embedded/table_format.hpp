/// @file
/// The version of the plan table's row layout, written in every exported PlanTable header just before the
/// coefficients whose rows it names, so that a header written for another layout fails to compile with a message
/// instead of running with its rows misread.
///
/// Format 2 has the motor-angle rows (theta_m, theta_m', plan_layout.hpp). A format-1 header has no format value: its
/// coefficients, a braced list, land on the format member and meet the constructor below whose static_assert says
/// what to do; the members before it are where they were, so every compiler reaches that conversion.
///
/// Depends only on <cstddef>: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

#include <cstddef>

namespace flexarm::embedded {

/// The row layout PlanTable reads.
inline constexpr int kPlanTableFormat = 2;

/// The tag an exported header writes as its table's format: TableFormatVersion<kPlanTableFormat>{}.
template <int Version>
struct TableFormatVersion {};

namespace detail {

/// Instantiated while the compiler chooses the format member's constructor, so that the message comes first.
template <int Version>
struct RequireCurrentFormat {
  static_assert(Version == kPlanTableFormat,
                "this plan table header was written for another table format than this flexarm reads: export the "
                "plan again with this flexarm (flexarm plan --format cpp, or plan_table_header())");
  using type = int;
};

/// Likewise for a braced list of numbers in the format's place: the coefficients of a header without a format.
template <std::size_t Count>
struct RejectUnversioned {
  static_assert(Count == 0,
                "this plan table header was written by an older flexarm (table format 1, without the motor-angle "
                "rows theta_m, theta_m'): its rows would be misread; export the plan again with this flexarm "
                "(flexarm plan --format cpp, or plan_table_header())");
  using type = int;
};

}  // namespace detail

/// A table's format: the current one by default (a table filled at run time, fill_plan_table()), or the one its
/// header was written for, which must be the current one.
struct TableFormat {
  int version = kPlanTableFormat;

  constexpr TableFormat() noexcept = default;

  template <int Version, typename detail::RequireCurrentFormat<Version>::type = 0>
  constexpr TableFormat(TableFormatVersion<Version>) noexcept : version(Version) {}  // NOLINT: implicit on purpose

  /// A header of format 1: its coefficients in the format's place.
  template <std::size_t Count, typename detail::RejectUnversioned<Count>::type = 0>
  constexpr TableFormat(const long double (&)[Count]) noexcept {}  // NOLINT: implicit on purpose
};

}  // namespace flexarm::embedded
