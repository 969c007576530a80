// The numeric layer (numeric.hpp) for Eigen column arrays of double: the batch (batch.hpp) and the
// fleet (fleet.hpp) evaluate the generic model on them. Needs Eigen 3.4.
//
// Exact: sqrt, pow, exp, log and cos are the std:: functions element by element (Eigen's packet
// versions round differently in the last bit; its sqrt is an approximation under EIGEN_FAST_MATH
// with AVX-512). Fast: Eigen's vectorised packet math. select, min and max are exact in both.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "badatp/numeric.hpp"

namespace badatp::num {

namespace detail {
template <class X>
inline constexpr bool is_eigen_array_v = std::is_base_of_v<Eigen::ArrayBase<X>, X>;

/// The plain double column array with the shape of an array expression (e.g. a comparison).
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

template <class X>
struct value_type<X, std::enable_if_t<detail::is_eigen_array_v<X>>> {
  using type = detail::double_array_t<X>;
};

template <class A>
struct Ops<A, std::enable_if_t<detail::is_eigen_array_v<A> && std::is_same_v<typename A::Scalar, double> &&
                               std::is_same_v<A, typename A::PlainObject>>> {
  using Mask = Eigen::Array<bool, A::RowsAtCompileTime, 1, Eigen::ColMajor, A::MaxRowsAtCompileTime, 1>;

  template <class M, class X, class Y>
  static A select(const M& c, const X& a, const Y& b) {
    const Eigen::Index n = detail::size_of(c, detail::size_of(a, detail::size_of(b, 1)));
    if constexpr (!detail::is_eigen_array_v<M>)
      return c ? A(detail::broadcast<A>(a, n)) : A(detail::broadcast<A>(b, n));
    else
      return c.select(detail::broadcast<A>(a, n), detail::broadcast<A>(b, n));
  }
  template <class X, class Y>
  static A min(const X& a, const Y& b) {  // b < a ? b : a
    if constexpr (detail::is_eigen_array_v<X> && detail::is_eigen_array_v<Y>)
      return (b < a).select(b, a);
    else if constexpr (detail::is_eigen_array_v<X>)
      return (a > b).select(A::Constant(a.size(), b), a);
    else
      return (b < a).select(b, A::Constant(b.size(), a));
  }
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
  template <class M>
  static bool any(const M& m) { return m.any(); }

  template <class X, class L>
  static A constant(const X& x, const L& like) {
    if constexpr (detail::is_eigen_array_v<X>)
      return x;
    else
      return A::Constant(like.size(), static_cast<double>(x));
  }

  template <class L>
  static Mask mask(bool b, const L& like) { return Mask::Constant(like.size(), b); }

  template <class F, class X>
  static A each(const X& x, F f) {
    A r = x;
    for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = f(r[i]);
    return r;
  }
  template <class X>
  static A sqrt(const X& x) { return each(x, [](double v) { return std::sqrt(v); }); }
  template <class X>
  static A pow(const X& x, double y) { return each(x, [y](double v) { return std::pow(v, y); }); }
  template <class X>
  static A exp(const X& x) { return each(x, [](double v) { return std::exp(v); }); }
  template <class X>
  static A log(const X& x) { return each(x, [](double v) { return std::log(v); }); }
  template <class X>
  static A cos(const X& x) { return each(x, [](double v) { return std::cos(v); }); }

  template <class X>
  static A fast_sqrt(const X& x) { return A(x).sqrt(); }
  // x^y as exp(y log x): Eigen's own vectorised pow needs SSE4.1 rounding (it is per element on
  // the x86-64 baseline); exp and log are vectorised on SSE2.
  template <class X>
  static A fast_pow(const X& x, double y) { return (y * A(x).log()).exp(); }
  template <class X>
  static A fast_exp(const X& x) { return A(x).exp(); }
  template <class X>
  static A fast_log(const X& x) { return A(x).log(); }
};

/// The block of the batch and the fleet: up to kBlockSize numbers on the stack (no allocation).
inline constexpr int kBlockSize = 128;
using Block = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kBlockSize, 1>;

}  // namespace badatp::num
