#pragma once
// What a registered fault type must be (faults/CMakeLists.txt checks every one in the generated
// fault_types.hpp, so that a type that lacks a part fails to compile with the part named): a
// parameter struct with
//   static constexpr std::string_view kType, kSummary, kExample   its YAML name, its physics in one
//                                                                   line and a one-line YAML example
//   template <class V> void visit(V& v)                            its fields (core/fields.hpp)
//   void validate(double duration_s) const                         throws on a bad value; duration_s
//                                                                   is the flight's, for the schedule
//   using Perturbation = ...                                       what a flight makes of it: a class
//                                                                   constructed from the struct, derived
//                                                                   from one plant interface
//                                                                   (plant/perturbation.hpp)
#include <concepts>
#include <string_view>

#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

namespace detail {
/// A stand-in visitor: whether visit(V&) can be called is all that is checked (its body is not
/// instantiated here; the readers of fields.hpp instantiate it).
struct AnyFieldVisitor {};
}  // namespace detail

template <class T>
concept FaultNames = requires {
  { T::kType } -> std::convertible_to<std::string_view>;
  { T::kSummary } -> std::convertible_to<std::string_view>;
  { T::kExample } -> std::convertible_to<std::string_view>;
};

template <class T>
concept FaultFields = requires(T& t, detail::AnyFieldVisitor& v) { t.visit(v); };

template <class T>
concept FaultValidation = requires(const T& t, double duration_s) {
  { t.validate(duration_s) } -> std::same_as<void>;
};

template <class P>
concept PlantPerturbation = std::derived_from<P, plant::VehiclePerturbation> ||
                            std::derived_from<P, plant::LinkPerturbation> ||
                            std::derived_from<P, plant::SensorPerturbation>;

template <class T>
concept FaultPerturbation = requires { typename T::Perturbation; } &&
                            PlantPerturbation<typename T::Perturbation> &&
                            std::constructible_from<typename T::Perturbation, const T&>;

/// A sensor fault states the stream it perturbs (sensor_stream.hpp): its window is checked against
/// that stream's ticks.
template <class T>
concept FaultStream = !std::derived_from<typename T::Perturbation, plant::SensorPerturbation> ||
                      requires { { T::kStream } -> std::convertible_to<SensorStream>; };

}  // namespace quadfault::faults
