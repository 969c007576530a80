/// @file
/// @brief The numeric layer (numeric.hpp) for Eigen column arrays of double.
///
/// The batch (batch.hpp) and the fleet (fleet.hpp) evaluate the generic model on these arrays. Needs
/// Eigen 3.4.
///
/// Exact: sqrt, pow, exp and log are the std:: functions element by element (Eigen's packet
/// versions round differently in the last bit; its sqrt is an approximation under EIGEN_FAST_MATH
/// with AVX-512). Fast: Eigen's vectorised packet math. select, min and max are exact in both.
/// The operands of the operations below are numbers or Eigen arrays of one size; the result has
/// that size. Units are those of the calling formula.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "badatp/model/numeric.hpp"

namespace badatp::num {

namespace detail {
template <class X>
inline constexpr bool is_eigen_array_v = std::is_base_of_v<Eigen::ArrayBase<X>, X>;

/// The plain double column array with the shape of an array expression (such as a comparison).
template <class X>
using double_array_t = Eigen::Array<double, X::RowsAtCompileTime, 1, Eigen::ColMajor, X::MaxRowsAtCompileTime, 1>;

/// `x` as an array of the shape of `like`: arrays pass through, numbers are broadcast.
template <class A, class X>
decltype(auto) broadcast(const X& x, Eigen::Index n) {
  if constexpr (is_eigen_array_v<X>)
    return (x);
  else
    return A::Constant(n, static_cast<double>(x));
}
template <class X>
Eigen::Index size_of(const X& x, Eigen::Index n) {
  if constexpr (is_eigen_array_v<X>)
    return x.size();
  else
    return n;
}
}  // namespace detail

/// The value type of an Eigen array expression: the plain double column array of its shape.
template <class X>
struct value_type<X, std::enable_if_t<detail::is_eigen_array_v<X>>> {
  /// The plain double column array with the shape of X.
  using type = detail::double_array_t<X>;
};

/// The operations on a plain Eigen column array of double A (num::Block, Eigen::ArrayXd, ...):
/// element by element; operands may be numbers (broadcast to the array's size) or arrays.
/// @tparam A the plain array type
template <class A>
struct Ops<A, std::enable_if_t<detail::is_eigen_array_v<A> && std::is_same_v<typename A::Scalar, double> &&
                               std::is_same_v<A, typename A::PlainObject>>> {
  /// The comparison result of A: a column array of bool of the same shape.
  using Mask = Eigen::Array<bool, A::RowsAtCompileTime, 1, Eigen::ColMajor, A::MaxRowsAtCompileTime, 1>;

  /// `c ? a : b` element by element.
  /// @param c a bool (chooses a or b whole) or a mask array
  /// @param a result where c holds (number or array)
  /// @param b result elsewhere (number or array)
  /// @return an array of the operands' size
  template <class M, class X, class Y>
  static A select(const M& c, const X& a, const Y& b) {
    const Eigen::Index n = detail::size_of(c, detail::size_of(a, detail::size_of(b, 1)));
    if constexpr (!detail::is_eigen_array_v<M>)
      return c ? A(detail::broadcast<A>(a, n)) : A(detail::broadcast<A>(b, n));
    else
      return c.select(detail::broadcast<A>(a, n), detail::broadcast<A>(b, n));
  }
  /// The smaller of a and b element by element, `b < a ? b : a`.
  /// @param a first operand (number or array)
  /// @param b second operand (number or array), in a's unit
  /// @return the element-wise minimum
  template <class X, class Y>
  static A min(const X& a, const Y& b) {  // b < a ? b : a
    if constexpr (detail::is_eigen_array_v<X> && detail::is_eigen_array_v<Y>)
      return (b < a).select(b, a);
    else if constexpr (detail::is_eigen_array_v<X>)
      return (a > b).select(A::Constant(a.size(), b), a);
    else
      return (b < a).select(b, A::Constant(b.size(), a));
  }
  /// The larger of a and b element by element, `a < b ? b : a`.
  /// @param a first operand (number or array)
  /// @param b second operand (number or array), in a's unit
  /// @return the element-wise maximum
  template <class X, class Y>
  static A max(const X& a, const Y& b) {  // a < b ? b : a
    if constexpr (detail::is_eigen_array_v<X> && detail::is_eigen_array_v<Y>)
      return (a < b).select(b, a);
    else if constexpr (detail::is_eigen_array_v<X>)
      return (a < b).select(A::Constant(a.size(), b), a);
    else
      return (b > a).select(b, A::Constant(b.size(), a));
  }
  /// Whether any element of the mask holds.
  /// @param m a mask array
  /// @return true when some element is true (false for an empty array)
  template <class M>
  static bool any(const M& m) { return m.any(); }
  /// Whether every element of the mask holds.
  /// @param m the mask
  /// @return m.all()
  template <class M>
  static bool all(const M& m) { return m.all(); }

  /// x in the shape of `like`: an array is returned as it is, a number is broadcast.
  /// @param x the value (number or array)
  /// @param like an array giving the size
  /// @return an array of like's size (or x)
  template <class X, class L>
  static A constant(const X& x, const L& like) {
    if constexpr (detail::is_eigen_array_v<X>)
      return x;
    else
      return A::Constant(like.size(), static_cast<double>(x));
  }

  /// The truth value b broadcast to the shape of `like`.
  /// @param b the value
  /// @param like an array giving the size
  /// @return a mask of like's size
  template <class L>
  static Mask mask(bool b, const L& like) { return Mask::Constant(like.size(), b); }

  /// f applied to every element of x (the exact policy's transcendental functions).
  /// @param x the operand (array)
  /// @param f a function double → double
  /// @return the array of f(x[i])
  template <class F, class X>
  static A each(const X& x, F f) {
    A r = x;
    for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = f(r[i]);
    return r;
  }
  /// std::sqrt element by element.
  /// @param x operand array, ≥ 0 (NaN below)
  /// @return √x
  template <class X>
  static A sqrt(const X& x) { return each(x, [](double v) { return std::sqrt(v); }); }
  /// std::pow element by element.
  /// @param x base array
  /// @param y exponent
  /// @return x^y
  template <class X>
  static A pow(const X& x, double y) { return each(x, [y](double v) { return std::pow(v, y); }); }
  /// std::exp element by element.
  /// @param x exponent array
  /// @return e^x
  template <class X>
  static A exp(const X& x) { return each(x, [](double v) { return std::exp(v); }); }
  /// std::log element by element.
  /// @param x operand array, > 0 (NaN below, −inf at 0)
  /// @return ln x
  template <class X>
  static A log(const X& x) { return each(x, [](double v) { return std::log(v); }); }

  /// Eigen's vectorised sqrt.
  /// @param x operand array, ≥ 0
  /// @return √x
  template <class X>
  static A fast_sqrt(const X& x) { return A(x).sqrt(); }
  // x^y as exp(y log x): Eigen's own vectorised pow needs SSE4.1 rounding (it is per element on
  // the x86-64 baseline); exp and log are vectorised on SSE2.
  /// x^y as exp(y ln x) with Eigen's vectorised exp and log.
  /// @param x base array, > 0 (NaN for x < 0 whatever y is)
  /// @param y exponent
  /// @return x^y
  template <class X>
  static A fast_pow(const X& x, double y) { return (y * A(x).log()).exp(); }
  /// Eigen's vectorised exp.
  /// @param x exponent array
  /// @return e^x
  template <class X>
  static A fast_exp(const X& x) { return A(x).exp(); }
  /// Eigen's vectorised log.
  /// @param x operand array, > 0
  /// @return ln x
  template <class X>
  static A fast_log(const X& x) { return A(x).log(); }
};

/// The block of the batch and the fleet: up to kBlockSize numbers on the stack (no allocation).
inline constexpr int kBlockSize = 128;
/// A block of up to kBlockSize doubles on the stack: the number type of the batch and the fleet kernel.
using Block = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kBlockSize, 1>;

}  // namespace badatp::num
