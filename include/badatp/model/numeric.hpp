/// @file
/// @brief The numeric layer under the generic model (namespace badatp::generic).
///
/// The few operations whose meaning depends on the number type — select, min, max, sqrt, pow, exp,
/// log — for `double` (one aircraft, one flight condition) here, and for Eigen arrays (a batch of
/// conditions, a block of a fleet) in numeric_eigen.hpp. Every formula of the model is written once
/// over its number type T on this layer; a scalar is a block of one.
///
/// Two numeric policies are the `Num` template argument of the formulas:
/// - `num::Exact` (the default): sqrt, pow, exp and log are the std:: functions, element by element,
///   so a block's numbers are those of the same formula on each element alone, bit for bit. The
///   batch and the fleet then agree exactly with point_performance() and step().
/// - `num::Fast`: on arrays, Eigen's vectorised packet math (pow, exp, log, sqrt); on double it is
///   Exact (there is nothing faster for one number). Results differ from Exact in the last bits of
///   each transcendental function (relative differences of about 1e-16 per call; see test_fleet).
///
/// select, min and max are the same in both policies and never approximate: min(a, b) is
/// `b < a ? b : a` and max(a, b) is `a < b ? b : a` element by element (a NaN in `a` propagates),
/// as std::min and std::max.
///
/// The operations carry no unit: their operands are in whatever unit the calling formula uses, and
/// they follow IEEE arithmetic (NaN in, NaN out; the domain of sqrt, pow and log is that of the
/// std:: functions).
#pragma once

#include <cmath>
#include <type_traits>

/// Inline always (GCC, Clang; MSVC: __forceinline): the glue of the point composition
/// (generic::point_at() and its steps), whose callers each fix phase, law and engine at compile
/// time. Left to the compiler, a large translation unit with many of these callers (a simulator, the
/// benchmark) emits them out of line and pays a call and the copies of the result per point.
#if defined(__GNUC__) || defined(__clang__)
#define BADATP_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define BADATP_ALWAYS_INLINE inline
#endif
#if defined(_MSC_VER) && !defined(__clang__)
#undef BADATP_ALWAYS_INLINE
#define BADATP_ALWAYS_INLINE __forceinline
#endif
/// Inline every call inside the function (GCC, Clang; elsewhere nothing): the fleet kernel's gather,
/// whose visits of the coefficients fold to fixed copies only when inlined whole.
#if defined(__GNUC__) || defined(__clang__)
#define BADATP_FLATTEN __attribute__((flatten))
#else
#define BADATP_FLATTEN
#endif
/// Never inline (GCC, Clang, MSVC): a rare path kept out of a hot function, whose own fast path then
/// stays small (AirAlongPath::at(): a flight without a weather field returns at its first test).
#if defined(__GNUC__) || defined(__clang__)
#define BADATP_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define BADATP_NOINLINE __declspec(noinline)
#else
#define BADATP_NOINLINE
#endif


/// The numeric layer: element-wise operations over a number type (double, or an Eigen column
/// array of double with numeric_eigen.hpp) and the numeric policies num::Exact and num::Fast.
namespace badatp::num {

/// Element-wise operations of a number type (specialised for double here and for Eigen arrays in
/// numeric_eigen.hpp; other types have no operations).
/// @tparam T the number type
/// @tparam Enable SFINAE hook of the specialisations
template <class T, class Enable = void>
struct Ops;

/// The value type of an operand: `double` for arithmetic types, an Eigen expression's plain array
/// type (numeric_eigen.hpp) otherwise.
/// @tparam X the operand type
/// @tparam Enable SFINAE hook of the specialisations
template <class X, class Enable = void>
struct value_type {
  /// The value type: double.
  using type = double;
};
/// The value type of an operand of type X (see value_type).
template <class X>
using value_t = typename value_type<X>::type;

/// The type of select(c, a, b), min(a, b), max(a, b): double when every operand is a number, the
/// array type when one of them is an array (numeric_eigen.hpp).
/// @tparam X the operand types
template <class... X>
struct common_type;
/// The common value type of operands of types X... (see common_type).
template <class... X>
using common_t = typename common_type<X...>::type;
/// One operand: its value type.
template <class X>
struct common_type<X> {
  /// The value type of X.
  using type = value_t<X>;
};
/// Several operands: the first one that is not a number decides.
template <class X, class Y, class... Z>
struct common_type<X, Y, Z...> {
  /// value_t of the first non-number operand, double if all are numbers.
  using type = std::conditional_t<std::is_same_v<value_t<X>, double>, common_t<Y, Z...>, value_t<X>>;
};

/// The operations on one number (one aircraft, one flight condition).
template <>
struct Ops<double> {
  /// The comparison result of a number: bool.
  using Mask = bool;
  /// `c ? a : b`.
  /// @param c condition
  /// @param a result where c holds
  /// @param b result elsewhere
  /// @return a or b
  static double select(bool c, double a, double b) noexcept { return c ? a : b; }
  /// The smaller number, `b < a ? b : a` (NaN in a propagates).
  /// @param a first operand
  /// @param b second operand
  /// @return the smaller of a and b
  static double min(double a, double b) noexcept { return b < a ? b : a; }
  /// The larger number, `a < b ? b : a` (NaN in a propagates).
  /// @param a first operand
  /// @param b second operand
  /// @return the larger of a and b
  static double max(double a, double b) noexcept { return a < b ? b : a; }
  /// std::sqrt.
  /// @param x operand, ≥ 0 (NaN below)
  /// @return √x
  static double sqrt(double x) noexcept { return std::sqrt(x); }
  /// std::pow.
  /// @param x base
  /// @param y exponent
  /// @return x^y
  static double pow(double x, double y) noexcept { return std::pow(x, y); }
  /// std::exp.
  /// @param x exponent
  /// @return e^x
  static double exp(double x) noexcept { return std::exp(x); }
  /// std::log.
  /// @param x operand, > 0 (−inf at 0, NaN below)
  /// @return ln x
  static double log(double x) noexcept { return std::log(x); }
  /// The Fast policy's sqrt: std::sqrt on a number.
  /// @param x operand, ≥ 0
  /// @return √x
  static double fast_sqrt(double x) noexcept { return std::sqrt(x); }
  /// The Fast policy's pow: std::pow on a number.
  /// @param x base
  /// @param y exponent
  /// @return x^y
  static double fast_pow(double x, double y) noexcept { return std::pow(x, y); }
  /// The Fast policy's exp: std::exp on a number.
  /// @param x exponent
  /// @return e^x
  static double fast_exp(double x) noexcept { return std::exp(x); }
  /// The Fast policy's log: std::log on a number.
  /// @param x operand, > 0
  /// @return ln x
  static double fast_log(double x) noexcept { return std::log(x); }
  /// A number as a number (the array version broadcasts it).
  /// @param x the value
  /// @return x
  static double constant(double x, double /*like*/) noexcept { return x; }
  /// A truth value as a mask (the array version broadcasts it).
  /// @param b the value
  /// @return b
  static bool mask(bool b, double /*like*/) noexcept { return b; }
  /// Whether the mask holds anywhere.
  /// @param b the mask
  /// @return b
  static bool any(bool b) noexcept { return b; }
  /// Whether the mask holds everywhere.
  /// @param b the mask
  /// @return b
  static bool all(bool b) noexcept { return b; }
};

/// The mask (comparison result) type of a number type: bool for double, an array of bool for an array.
template <class T>
using mask_t = typename Ops<T>::Mask;

/// `c ? a : b`, element by element (the operands may mix numbers and arrays).
/// @param c condition: a bool or a mask array
/// @param a result where c holds (number or array)
/// @param b result elsewhere (number or array)
/// @return a number, or an array of the operands' size
template <class M, class A, class B>
common_t<A, B, M> select(const M& c, const A& a, const B& b) {
  return Ops<common_t<A, B, M>>::select(c, a, b);
}
/// The smaller of a and b, element by element (`b < a ? b : a`).
/// @param a first operand (number or array)
/// @param b second operand (number or array), in a's unit
/// @return the element-wise minimum
template <class A, class B>
common_t<A, B> min(const A& a, const B& b) {
  return Ops<common_t<A, B>>::min(a, b);
}
/// The larger of a and b, element by element (`a < b ? b : a`).
/// @param a first operand (number or array)
/// @param b second operand (number or array), in a's unit
/// @return the element-wise maximum
template <class A, class B>
common_t<A, B> max(const A& a, const B& b) {
  return Ops<common_t<A, B>>::max(a, b);
}
/// min(max(x, lo), hi), element by element, as std::clamp for lo ≤ hi.
/// @param x the value (number or array)
/// @param lo lower bound, in x's unit
/// @param hi upper bound, in x's unit (≥ lo)
/// @return x clamped to [lo, hi]
template <class X, class L, class H>
common_t<X, L, H> clamp(const X& x, const L& lo, const H& hi) {
  return min(max(x, lo), hi);
}
/// x (a number or an array) in the shape of `like`: a number, or an array of like's size.
/// @param like a number or an array giving the shape
/// @param x the value: a number (broadcast) or an array (returned as it is)
/// @return x as a number or an array
template <class L, class X>
common_t<L, X> constant_like(const L& like, const X& x) {
  return Ops<common_t<L, X>>::constant(x, like);
}
/// The mask b (true or false) in the shape of `like`.
/// @param like a number or an array giving the shape
/// @param b the truth value
/// @return b, or an array of b of like's size
template <class L>
mask_t<common_t<L>> mask_like(const L& like, bool b) {
  return Ops<common_t<L>>::mask(b, like);
}
/// Whether the mask holds anywhere (for a bool: whether it holds).
/// @param m a bool or a mask array
/// @return true when some element is true
template <class M>
bool any(const M& m) {
  return Ops<common_t<M>>::any(m);
}
/// Whether the mask holds everywhere (for a bool: whether it holds).
/// @param m a bool or a mask array
/// @return true when every element is true
template <class M>
bool all(const M& m) {
  return Ops<common_t<M>>::all(m);
}
/// 1 where c holds, 0 elsewhere.
/// @param c a bool or a mask array
/// @return 1.0 or 0.0 element by element
template <class M>
common_t<M> flag(const M& c) {
  return select(c, 1.0, 0.0);
}

/// The exact policy: the std:: functions element by element (bit-identical to the scalar code).
/// Default `Num` of every generic formula.
struct Exact {
  /// Square root: the std:: function element by element.
  /// @param x operand (number or array), ≥ 0 element by element (NaN below)
  /// @return √x element by element
  template <class X>
  static value_t<X> sqrt(const X& x) { return Ops<value_t<X>>::sqrt(x); }
  /// Power: the std:: function element by element.
  /// @param x base (number or array), > 0 for a non-integer y
  /// @param y exponent
  /// @return x^y element by element
  template <class X>
  static value_t<X> pow(const X& x, double y) { return Ops<value_t<X>>::pow(x, y); }
  /// Exponential: the std:: function element by element.
  /// @param x exponent (number or array)
  /// @return e^x element by element
  template <class X>
  static value_t<X> exp(const X& x) { return Ops<value_t<X>>::exp(x); }
  /// Natural logarithm: the std:: function element by element.
  /// @param x operand (number or array), > 0 (NaN below, −inf at 0)
  /// @return ln x element by element
  template <class X>
  static value_t<X> log(const X& x) { return Ops<value_t<X>>::log(x); }
};

/// The fast policy: vectorised packet math on arrays (Eigen's pow, exp, log, sqrt); Exact on double.
struct Fast {
  /// Square root: Eigen's vectorised packet math on arrays, std:: on double.
  /// @param x operand (number or array), ≥ 0 element by element (NaN below)
  /// @return √x element by element
  template <class X>
  static value_t<X> sqrt(const X& x) { return Ops<value_t<X>>::fast_sqrt(x); }
  /// Power: exp(y ln x) with Eigen's vectorised exp and log on arrays, std::pow on double.
  /// @param x base (number or array), > 0 (on arrays NaN for x < 0 whatever y is)
  /// @param y exponent
  /// @return x^y element by element
  template <class X>
  static value_t<X> pow(const X& x, double y) { return Ops<value_t<X>>::fast_pow(x, y); }
  /// Exponential: Eigen's vectorised packet math on arrays, std:: on double.
  /// @param x exponent (number or array)
  /// @return e^x element by element
  template <class X>
  static value_t<X> exp(const X& x) { return Ops<value_t<X>>::fast_exp(x); }
  /// Natural logarithm: Eigen's vectorised packet math on arrays, std:: on double.
  /// @param x operand (number or array), > 0 (NaN below, −inf at 0)
  /// @return ln x element by element
  template <class X>
  static value_t<X> log(const X& x) { return Ops<value_t<X>>::fast_log(x); }
};

}  // namespace badatp::num
