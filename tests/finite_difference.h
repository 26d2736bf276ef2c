// The suites' one numerical derivative: central differences of a function
// of a number (or of a vector along a direction), against which the closed
// forms are checked. Truncation ~h^2 f'''/6 (first) and ~h^2 f''''/12
// (second), rounding ~eps |f| / h and ~eps |f| / h^2: each suite names its
// step and tolerance.
#ifndef KUBIR_TESTS_FINITE_DIFFERENCE_H_
#define KUBIR_TESTS_FINITE_DIFFERENCE_H_

#include <type_traits>

namespace kubir::testing {

// f'(x) ~ (f(x + h) - f(x - h)) / 2h
template <class F, class X>
auto CentralDifference(const F& f, const X& x, double h)
    -> std::decay_t<decltype(f(x))> {
  return (f(x + h) - f(x - h)) / (2 * h);
}

// the derivative along `dir`: (f(x + h dir) - f(x - h dir)) / 2h
template <class F, class X, class D>
auto CentralDifference(const F& f, const X& x, const D& dir, double h)
    -> std::decay_t<decltype(f(x))> {
  return (f(x + h * dir) - f(x - h * dir)) / (2 * h);
}

// f''(x) ~ (f(x + h) - 2 f(x) + f(x - h)) / h^2
template <class F, class X>
auto SecondDifference(const F& f, const X& x, double h)
    -> std::decay_t<decltype(f(x))> {
  return (f(x + h) - 2 * f(x) + f(x - h)) / (h * h);
}

}  // namespace kubir::testing

#endif  // KUBIR_TESTS_FINITE_DIFFERENCE_H_
