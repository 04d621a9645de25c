/// @file
/// @brief A fixed-size Eigen vector that knows what it holds, so that one quantity cannot be
/// passed where another of the same size is expected.
///
/// Pose, IntegratorState and PowerForm are all three numbers; Velocity, Wrench and the wheel
/// pairs are all two. As plain `Eigen::Matrix` typedefs they are one type, and passing a wrench
/// to a velocity function compiles. A TaggedVector is an `Eigen::Matrix` (same layout, same
/// operations, no cost) with a tag type that makes it distinct:
/// - it converts implicitly from an untyped Eigen expression (`a + b`, `Zero()`, a block,
///   a plain `Eigen::Matrix`), since such an expression has no meaning of its own;
/// - it never converts from a TaggedVector with another tag: that is the compile error.
/// Arithmetic works as on Eigen vectors and yields untyped expressions.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <utility>

namespace unicycle_control {

template <typename Tag, typename Scalar, int Rows>
class TaggedVector;

namespace detail {

template <typename T>
struct IsTaggedVector : std::false_type {};
template <typename Tag, typename Scalar, int Rows>
struct IsTaggedVector<TaggedVector<Tag, Scalar, Rows>> : std::true_type {};

template <typename Derived>
std::true_type derives_from_eigen_base(const Eigen::EigenBase<Derived>* /*unused*/);
std::false_type derives_from_eigen_base(...);

// An Eigen expression or matrix that is not a TaggedVector: what a TaggedVector may be built
// from. Tested on the argument's own type, so a TaggedVector is never seen as its Eigen base.
// (Some expressions, VectorBlock for one, derive from EigenBase of another expression type.)
template <typename T>
inline constexpr bool kIsUntypedEigen =
    decltype(derives_from_eigen_base(std::declval<const T*>()))::value && !IsTaggedVector<T>::value;

template <typename T, typename Scalar, int Rows, bool = kIsUntypedEigen<T>>
struct IsCompatibleEigen : std::false_type {};
// Same scalar (Eigen never converts scalars implicitly) and a size that can be Rows x 1.
template <typename T, typename Scalar, int Rows>
struct IsCompatibleEigen<T, Scalar, Rows, true>
    : std::bool_constant<std::is_same_v<typename T::Scalar, Scalar> &&
                         (T::RowsAtCompileTime == Rows || T::RowsAtCompileTime == Eigen::Dynamic) &&
                         (T::ColsAtCompileTime == 1 || T::ColsAtCompileTime == Eigen::Dynamic)> {};

}  // namespace detail

/// @brief True for TaggedVector types.
template <typename T>
inline constexpr bool kIsTaggedVector = detail::IsTaggedVector<std::decay_t<T>>::value;

/// @brief An `Eigen::Matrix<Scalar, Rows, 1>` distinguished by @p Tag.
/// @tparam Tag an empty type naming the quantity
template <typename Tag, typename Scalar, int Rows>
class TaggedVector : public Eigen::Matrix<Scalar, Rows, 1> {
 public:
  using Base = Eigen::Matrix<Scalar, Rows, 1>;  ///< the untyped Eigen vector
  using TagType = Tag;                          ///< what the vector holds

  /// @brief Uninitialised, like an Eigen fixed-size vector.
  TaggedVector() = default;

  /// @brief From its Rows coefficients, in order.
  template <typename... Coefficients,
            std::enable_if_t<sizeof...(Coefficients) == Rows && (Rows >= 2) &&
                                 (std::is_convertible_v<const Coefficients&, Scalar> && ...),
                             int> = 0>
  TaggedVector(const Coefficients&... coefficients)  // NOLINT(google-explicit-constructor)
      : Base(Scalar(coefficients)...) {}

  /// @brief From an untyped Eigen expression of the same scalar and size (never from another
  /// quantity).
  template <typename Other,
            std::enable_if_t<detail::IsCompatibleEigen<Other, Scalar, Rows>::value, int> = 0>
  TaggedVector(const Other& other)  // NOLINT(google-explicit-constructor)
      : Base(other) {}

  /// @brief Assigns an untyped Eigen expression of the same size.
  template <typename Other,
            std::enable_if_t<detail::IsCompatibleEigen<Other, Scalar, Rows>::value, int> = 0>
  TaggedVector& operator=(const Other& other) {
    Base::operator=(other);
    return *this;
  }

  /// @brief The untyped Eigen vector (to pass the numbers on deliberately as another quantity).
  const Base& raw() const noexcept { return *this; }
};

}  // namespace unicycle_control

/// @cond
namespace Eigen::internal {
// Eigen's traits of the underlying vector, so that Eigen::Map<Pose> and friends work (Map,
// like Eigen's other wrappers, looks its argument's traits up by the argument's own type).
template <typename Tag, typename Scalar, int Rows>
struct traits<unicycle_control::TaggedVector<Tag, Scalar, Rows>>
    : traits<Eigen::Matrix<Scalar, Rows, 1>> {};

template <typename Tag, typename Scalar, int Rows>
struct evaluator<unicycle_control::TaggedVector<Tag, Scalar, Rows>>
    : evaluator<Eigen::Matrix<Scalar, Rows, 1>> {
  explicit evaluator(const unicycle_control::TaggedVector<Tag, Scalar, Rows>& vector)
      : evaluator<Eigen::Matrix<Scalar, Rows, 1>>(vector) {}
};
}  // namespace Eigen::internal
/// @endcond
