#pragma once
// The usual std::visit helper: one callable from several lambdas.
namespace quadfault::faults {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace quadfault::faults
