// Overloaded: a visitor made of lambdas, for std::visit over a variant (the C++17 idiom).
#pragma once

namespace softgfx {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

}  // namespace softgfx
