#pragma once
// The usual std::visit helper: one callable from several lambdas.
// Internal (detail/): scenario_flight.cpp.
namespace quadfault::faults {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
/// The deduction guide C++20's aggregate deduction makes unnecessary, which clang 14 lacks.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace quadfault::faults
