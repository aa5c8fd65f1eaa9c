// The planner's keys in one table: for each PlannerParameters member the name a map
// file's "planner" block and `--set` use, the member it sets, its unit, the values
// validate() accepts and a one-line meaning. The map reader and writer, the CLI's
// help, the OMPL adapter's parameters and README's table of planner keys are all made
// from it. Constant data only: no I/O, nothing allocated, nothing run at start-up.
#pragma once

#include <cstddef>
#include <limits>
#include <string_view>
#include <type_traits>

#include "homotopath/problem.hpp"

namespace homotopath {

enum class PlannerKeyKind {
  number,   ///< a double member
  integer,  ///< an int or long member
  boolean,  ///< a bool member
  choice,   ///< an enum member, named by one of its choices
};

/// The numbers validate() accepts for a key, from `lowest` to `highest`, each end
/// included unless it is open. An open infinite end only says "finite". Conditions
/// between keys (m1 != m2) are in the key's range text, not here.
struct NumericRange {
  double lowest = -std::numeric_limits<double>::infinity();
  bool lowest_open = true;
  double highest = std::numeric_limits<double>::infinity();
  bool highest_open = true;

  constexpr bool contains(double value) const {
    return (lowest_open ? value > lowest : value >= lowest) &&
           (highest_open ? value < highest : value <= highest);
  }
};

/// Values a parameter sweep tries: low, low + step, ... up to high, all inside the
/// key's range (the OMPL adapter's range suggestion "low:step:high").
struct ParameterSweep {
  double low = 0, step = 0, high = 0;
};

/// One planner key. Exactly one of the access fields is set, as `kind` says.
struct PlannerKey {
  const char* name = "";  ///< as in a map file's "planner" block and after --set
  PlannerKeyKind kind = PlannerKeyKind::number;
  const char* unit = "";   ///< "" when the value has no unit
  const char* range = "";  ///< the values validate() accepts, as text
  NumericRange numeric{};  ///< number and integer keys
  ParameterSweep sweep{};  ///< number and integer keys
  const char* doc = "";    ///< what the key means, in one line

  double PlannerParameters::*number = nullptr;
  int PlannerParameters::*int_member = nullptr;
  long PlannerParameters::*long_member = nullptr;
  bool PlannerParameters::*boolean = nullptr;
  /// Choice keys: the names of the enum's values, in the enum's order (0, 1, ...).
  const char* const* choices = nullptr;
  std::size_t choice_count = 0;
  int (*get_choice)(const PlannerParameters&) = nullptr;
  void (*set_choice)(PlannerParameters&, int) = nullptr;

  // Integer keys: the member's value and the values its type holds.
  constexpr long long integer_value(const PlannerParameters& k) const {
    return int_member != nullptr ? k.*int_member : k.*long_member;
  }
  /// `value` must lie in [integer_lowest(), integer_highest()].
  constexpr void set_integer(PlannerParameters& k, long long value) const {
    if (int_member != nullptr)
      k.*int_member = static_cast<int>(value);
    else
      k.*long_member = static_cast<long>(value);
  }
  constexpr long long integer_lowest() const {
    return int_member != nullptr ? std::numeric_limits<int>::min()
                                 : std::numeric_limits<long>::min();
  }
  constexpr long long integer_highest() const {
    return int_member != nullptr ? std::numeric_limits<int>::max()
                                 : std::numeric_limits<long>::max();
  }

  // Choice keys: the name of the member's value; setting by name is false for a
  // name that is not one of the choices (and leaves `k` as it was).
  constexpr const char* choice_name(const PlannerParameters& k) const {
    return choices[get_choice(k)];
  }
  constexpr bool choose(PlannerParameters& k, std::string_view choice) const {
    for (std::size_t i = 0; i < choice_count; ++i) {
      if (choice == choices[i]) {
        set_choice(k, static_cast<int>(i));
        return true;
      }
    }
    return false;
  }
};

namespace detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

template <class Enum, Enum PlannerParameters::*member>
constexpr int enum_index(const PlannerParameters& k) {
  return static_cast<int>(k.*member);
}
template <class Enum, Enum PlannerParameters::*member>
constexpr void set_enum_index(PlannerParameters& k, int index) {
  k.*member = static_cast<Enum>(index);
}

constexpr PlannerKey number_key(const char* name, double PlannerParameters::*member,
                                const char* unit, const char* range, NumericRange numeric,
                                ParameterSweep sweep, const char* doc) {
  PlannerKey key{};
  key.name = name;
  key.kind = PlannerKeyKind::number;
  key.unit = unit;
  key.range = range;
  key.numeric = numeric;
  key.sweep = sweep;
  key.doc = doc;
  key.number = member;
  return key;
}

template <class Integer>
constexpr PlannerKey integer_key(const char* name, Integer PlannerParameters::*member,
                                 const char* range, NumericRange numeric, ParameterSweep sweep,
                                 const char* doc) {
  PlannerKey key{};
  key.name = name;
  key.kind = PlannerKeyKind::integer;
  key.range = range;
  key.numeric = numeric;
  key.sweep = sweep;
  key.doc = doc;
  if constexpr (std::is_same_v<Integer, int>)
    key.int_member = member;
  else
    key.long_member = member;
  return key;
}

constexpr PlannerKey boolean_key(const char* name, bool PlannerParameters::*member,
                                 const char* doc) {
  PlannerKey key{};
  key.name = name;
  key.kind = PlannerKeyKind::boolean;
  key.range = "true or false";
  key.doc = doc;
  key.boolean = member;
  return key;
}

template <class Enum, Enum PlannerParameters::*member, std::size_t count>
constexpr PlannerKey choice_key(const char* name, const char* const (&choices)[count],
                                const char* range, const char* doc) {
  PlannerKey key{};
  key.name = name;
  key.kind = PlannerKeyKind::choice;
  key.range = range;
  key.doc = doc;
  key.choices = choices;
  key.choice_count = count;
  key.get_choice = &enum_index<Enum, member>;
  key.set_choice = &set_enum_index<Enum, member>;
  return key;
}

// The names of PlannerMode's and RectangleModel's values, in their order; the same
// as to_string() (tests/test_parameter_table.cpp checks it).
inline constexpr const char* kModeChoices[] = {"auto", "paper"};
inline constexpr const char* kRectangleModelChoices[] = {"contain", "paper"};

constexpr NumericRange any_finite() {
  return {};
}
constexpr NumericRange above(double lowest) {
  return {lowest, true, kInfinity, true};
}
constexpr NumericRange at_least(double lowest) {
  return {lowest, false, kInfinity, true};
}
constexpr NumericRange between_open(double lowest, double highest) {
  return {lowest, true, highest, true};
}
constexpr NumericRange between_closed(double lowest, double highest) {
  return {lowest, false, highest, false};
}

}  // namespace detail

/// Every planner key, in the order map and result files write them. Lengths are in
/// normalised units, where the map's box is the unit square.
inline constexpr PlannerKey kPlannerKeys[] = {
    detail::choice_key<PlannerMode, &PlannerParameters::mode>(
        "mode", detail::kModeChoices, "auto or paper",
        "auto: route, automatic repulsions, adaptive steps; paper: the paper's method"),
    detail::number_key("m1", &PlannerParameters::m1, "", "finite, != m2; auto mode: != -1",
                       detail::any_finite(), {-20, 0.5, 20},
                       "slope of the line L1 through the goal (eq. 9)"),
    detail::number_key("m2", &PlannerParameters::m2, "", "finite, != m1", detail::any_finite(),
                       {-20, 0.5, 20}, "slope of the line L2 through the goal (eq. 10)"),
    detail::number_key("r0", &PlannerParameters::r0, "normalised", "> 0", detail::above(0),
                       {0.0001, 0.0001, 0.5}, "initial sphere radius"),
    detail::number_key("delta", &PlannerParameters::delta, "", ">= 1", detail::at_least(1),
                       {1, 0.5, 10},
                       "eq. 37: the variable radius stays in [r0, delta*r0] (paper mode)"),
    detail::number_key("tolerance", &PlannerParameters::tolerance, "", "> 0", detail::above(0),
                       {1e-12, 1e-7, 1e-2}, "err of eq. 26 on |HS| (paper mode)"),
    detail::integer_key("max_newton", &PlannerParameters::max_newton, ">= 1", detail::at_least(1),
                        {1, 1, 200}, "jmax: Newton iterations per corrector run (paper mode)"),
    detail::number_key("rotation_deg", &PlannerParameters::rotation_deg, "degrees", "in (0, 180)",
                       detail::between_open(0, 180), {5, 5, 175},
                       "theta of the reversal correction (eq. 34)"),
    detail::boolean_key("variable_radius", &PlannerParameters::variable_radius,
                        "eq. 37 with the centre shift of eq. 38; false keeps r = r0 (paper mode)"),
    detail::integer_key(
        "eta", &PlannerParameters::eta, "0, or an integer in [1, 32]",
        detail::between_closed(0, 32), {1, 1, 32},
        "super-ellipse sharpness of eq. 6; 0: the mode's default (paper 2, auto 8)"),
    detail::integer_key("max_steps", &PlannerParameters::max_steps, ">= 1", detail::at_least(1),
                        {1, 1000, 10000000}, "sphere steps before the trace ends with max_steps"),
    detail::choice_key<RectangleModel, &PlannerParameters::rectangle_model>(
        "rectangle_model", detail::kRectangleModelChoices, "contain or paper",
        "contain: a super-ellipse containing the inflated rectangle; paper: eq. 6 as printed"),
    detail::number_key("reversal_angle_deg", &PlannerParameters::reversal_angle_deg, "degrees",
                       "in (0, 180)", detail::between_open(0, 180), {5, 5, 175},
                       "angle under which a corrected point is a reversal (eq. 28)"),
    detail::number_key("workspace_margin", &PlannerParameters::workspace_margin, "normalised",
                       ">= 0", detail::at_least(0), {0, 0.1, 2},
                       "paper mode without bounds: how far the curve may leave the map's box"),
    detail::number_key("clearance", &PlannerParameters::clearance, "normalised", "> 0",
                       detail::above(0), {0.001, 0.001, 0.1},
                       "auto mode: the room the route keeps from the inflated obstacles"),
    detail::number_key("large_map_route_weight", &PlannerParameters::large_map_route_weight, "",
                       ">= 1", detail::at_least(1), {1, 0.05, 2},
                       "auto mode, maps of more than 2000 obstacles: the route is at most this "
                       "many times the shortest (A* weight; 1: the shortest)"),
};

inline constexpr std::size_t kPlannerKeyCount = sizeof kPlannerKeys / sizeof kPlannerKeys[0];

/// The key called `name`, or nullptr.
constexpr const PlannerKey* find_planner_key(std::string_view name) {
  for (const PlannerKey& key : kPlannerKeys)
    if (name == key.name) return &key;
  return nullptr;
}

}  // namespace homotopath
