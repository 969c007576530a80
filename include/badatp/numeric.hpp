// The numeric layer under the generic model (namespace badatp::generic): the few operations whose
// meaning depends on the number type — select, min, max, sqrt, pow, exp, log — for `double` (one
// aircraft, one flight condition) here, and for Eigen arrays (a batch of conditions, a block of a
// fleet) in numeric_eigen.hpp. Every formula of the model is written once over its number type T on
// this layer; a scalar is a block of one.
//
// Two numeric policies are the `Num` template argument of the formulas:
// - `num::Exact` (the default): sqrt, pow, exp and log are the std:: functions, element by element,
//   so a block's numbers are those of the same formula on each element alone, bit for bit. The
//   batch and the fleet then agree exactly with point_performance() and step().
// - `num::Fast`: on arrays, Eigen's vectorised packet math (pow, exp, log, sqrt); on double it is
//   Exact (there is nothing faster for one number). Results differ from Exact in the last bits of
//   each transcendental function (relative differences of about 1e-16 per call; see test_fleet).
//
// select, min and max are the same in both policies and never approximate: min(a, b) is
// `b < a ? b : a` and max(a, b) is `a < b ? b : a` element by element (a NaN in `a` propagates),
// as std::min and std::max.
#pragma once

#include <cmath>
#include <type_traits>

namespace badatp::num {

/// Element-wise operations of a number type (specialised for Eigen arrays in numeric_eigen.hpp).
template <class T, class Enable = void>
struct Ops;

/// The value type of an operand: `double` for arithmetic types, an Eigen expression's plain array
/// type (numeric_eigen.hpp) otherwise.
template <class X, class Enable = void>
struct value_type {
  using type = double;
};
template <class X>
using value_t = typename value_type<X>::type;

/// The type of select(c, a, b), min(a, b), max(a, b): double when every operand is a number, the
/// array type when one of them is an array (numeric_eigen.hpp).
template <class... X>
struct common_type;
template <class... X>
using common_t = typename common_type<X...>::type;
template <class X>
struct common_type<X> {
  using type = value_t<X>;
};
template <class X, class Y, class... Z>
struct common_type<X, Y, Z...> {
  using type = std::conditional_t<std::is_same_v<value_t<X>, double>, common_t<Y, Z...>, value_t<X>>;
};

template <>
struct Ops<double> {
  using Mask = bool;
  static double select(bool c, double a, double b) noexcept { return c ? a : b; }
  static double min(double a, double b) noexcept { return b < a ? b : a; }
  static double max(double a, double b) noexcept { return a < b ? b : a; }
  static double sqrt(double x) noexcept { return std::sqrt(x); }
  static double pow(double x, double y) noexcept { return std::pow(x, y); }
  static double exp(double x) noexcept { return std::exp(x); }
  static double log(double x) noexcept { return std::log(x); }
  static double cos(double x) noexcept { return std::cos(x); }
  static double fast_sqrt(double x) noexcept { return std::sqrt(x); }
  static double fast_pow(double x, double y) noexcept { return std::pow(x, y); }
  static double fast_exp(double x) noexcept { return std::exp(x); }
  static double fast_log(double x) noexcept { return std::log(x); }
  static double constant(double x, double /*like*/) noexcept { return x; }
  static bool mask(bool b, double /*like*/) noexcept { return b; }
  static bool any(bool b) noexcept { return b; }
};

/// The mask (comparison result) type of a number type: bool for double.
template <class T>
using mask_t = typename Ops<T>::Mask;

/// `c ? a : b`, element by element (the operands may mix numbers and arrays).
template <class M, class A, class B>
common_t<A, B, M> select(const M& c, const A& a, const B& b) {
  return Ops<common_t<A, B, M>>::select(c, a, b);
}
/// The smaller of a and b, element by element (`b < a ? b : a`).
template <class A, class B>
common_t<A, B> min(const A& a, const B& b) {
  return Ops<common_t<A, B>>::min(a, b);
}
/// The larger of a and b, element by element (`a < b ? b : a`).
template <class A, class B>
common_t<A, B> max(const A& a, const B& b) {
  return Ops<common_t<A, B>>::max(a, b);
}
/// min(max(x, lo), hi), element by element, as std::clamp for lo ≤ hi.
template <class X, class L, class H>
common_t<X, L, H> clamp(const X& x, const L& lo, const H& hi) {
  return min(max(x, lo), hi);
}
/// x (a number or an array) in the shape of `like`: a number, or an array of like's size.
template <class L, class X>
common_t<L, X> constant_like(const L& like, const X& x) {
  return Ops<common_t<L, X>>::constant(x, like);
}
/// The mask b (true or false) in the shape of `like`.
template <class L>
mask_t<common_t<L>> mask_like(const L& like, bool b) {
  return Ops<common_t<L>>::mask(b, like);
}
/// Whether the mask holds anywhere (for a bool: whether it holds).
template <class M>
bool any(const M& m) {
  return Ops<common_t<M>>::any(m);
}
/// 1 where c holds, 0 elsewhere.
template <class M>
common_t<M> flag(const M& c) {
  return select(c, 1.0, 0.0);
}

/// The exact policy: the std:: functions element by element (bit-identical to the scalar code).
struct Exact {
  template <class X>
  static value_t<X> sqrt(const X& x) { return Ops<value_t<X>>::sqrt(x); }
  template <class X>
  static value_t<X> pow(const X& x, double y) { return Ops<value_t<X>>::pow(x, y); }
  template <class X>
  static value_t<X> exp(const X& x) { return Ops<value_t<X>>::exp(x); }
  template <class X>
  static value_t<X> log(const X& x) { return Ops<value_t<X>>::log(x); }
  template <class X>
  static value_t<X> cos(const X& x) { return Ops<value_t<X>>::cos(x); }
};

/// The fast policy: vectorised packet math on arrays (Eigen's pow, exp, log, sqrt); Exact on double.
struct Fast {
  template <class X>
  static value_t<X> sqrt(const X& x) { return Ops<value_t<X>>::fast_sqrt(x); }
  template <class X>
  static value_t<X> pow(const X& x, double y) { return Ops<value_t<X>>::fast_pow(x, y); }
  template <class X>
  static value_t<X> exp(const X& x) { return Ops<value_t<X>>::fast_exp(x); }
  template <class X>
  static value_t<X> log(const X& x) { return Ops<value_t<X>>::fast_log(x); }
  template <class X>
  static value_t<X> cos(const X& x) { return Ops<value_t<X>>::cos(x); }
};

}  // namespace badatp::num
