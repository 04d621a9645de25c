// tagged_vector.hpp: distinct quantities are distinct types at no cost. What must not compile
// is checked by tests/compile/type_errors.cpp; here the conversions that must work, the ones
// that must not (as type traits), and that the layout is Eigen's.
#include <array>
#include <catch2/catch.hpp>
#include <type_traits>

#include "unicycle_control/differential_drive.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/tagged_vector.hpp"

using namespace unicycle_control;

TEST_CASE("a tagged vector has the layout of its Eigen vector", "[types]") {
  STATIC_REQUIRE(sizeof(Posed) == sizeof(Eigen::Vector3d));
  STATIC_REQUIRE(alignof(Velocityd) == alignof(Eigen::Vector2d));
  STATIC_REQUIRE(sizeof(DynamicStatef) == sizeof(Eigen::Matrix<float, 5, 1>));
  STATIC_REQUIRE(std::is_trivially_copyable_v<Wrenchd> ==
                 std::is_trivially_copyable_v<Eigen::Vector2d>);
  STATIC_REQUIRE(std::is_base_of_v<Eigen::Matrix<double, 2, 1>, Velocityd>);
  STATIC_REQUIRE(kIsTaggedVector<Posed> && !kIsTaggedVector<Eigen::Vector3d>);
}

TEST_CASE("quantities of the same size do not convert into each other", "[types]") {
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Wrenchd, Velocityd>);
  STATIC_REQUIRE_FALSE(std::is_constructible_v<Velocityd, Wrenchd>);
  STATIC_REQUIRE_FALSE(std::is_assignable_v<Velocityd&, Wrenchd>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<DoubleIntegratorStated, DynamicStated>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<IntegratorStated, Posed>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<PowerFormd, IntegratorStated>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<WheelSpeedsd, WheelTorquesd>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<IntegratorInputd, Velocityd>);
  // Nor across scalar types or sizes, nor from a matrix with more than one column.
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Posef, Posed>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Eigen::Vector2d, Posed>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Eigen::Matrix3d, Posed>);
  STATIC_REQUIRE(std::is_convertible_v<Eigen::VectorXd, Posed>);  // sized at run time
  // The coefficient constructor takes exactly Rows values, each convertible to Scalar.
  STATIC_REQUIRE(std::is_constructible_v<Posed, double, double, double>);
  STATIC_REQUIRE_FALSE(std::is_constructible_v<Posed, double, double>);
  STATIC_REQUIRE_FALSE(std::is_constructible_v<Velocityd, double, double, double>);
  STATIC_REQUIRE_FALSE(std::is_constructible_v<Velocityd, double, const char*>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Eigen::Vector3f, Posed>);
}

TEST_CASE("untyped Eigen values and expressions convert to a quantity", "[types]") {
  STATIC_REQUIRE(std::is_convertible_v<Eigen::Vector2d, Velocityd>);
  // The rule's price, documented (docs/usage.md, "Types"): an expression of one quantity is
  // untyped, so `Wrenchd w = velocity * 1.0;` compiles. Named values are what the types guard.
  STATIC_REQUIRE(std::is_convertible_v<decltype(Velocityd() * 1.0), Wrenchd>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<Velocityd, Wrenchd>);
  const Velocityd a(1.0, 2.0);
  const Velocityd b = Velocityd::Zero();
  const Velocityd sum = a + b * 2.0;  // an expression has no quantity of its own
  CHECK(sum == a);
  const DynamicStated state(1.0, 2.0, 3.0, 4.0, 5.0);
  const Posed pose = state.head<3>();  // a block
  CHECK(pose == Posed(1.0, 2.0, 3.0));
  Wrenchd w;
  w << 3.0, 4.0;
  w = w.cwiseAbs();
  CHECK(w == Wrenchd(3.0, 4.0));
  // raw() is the deliberate way to reuse the numbers as another quantity.
  const Velocityd reused(w.raw());
  CHECK(reused[0] == 3.0);
  CHECK(reused[1] == 4.0);
  // Coefficient constructors take any arithmetic type, converted to Scalar.
  const Posef f(1, 2.5, 3.0F);
  CHECK(f[1] == 2.5F);
}

TEST_CASE("a quantity maps onto a plain array with Eigen::Map", "[types]") {
  // The way a user reads a message's double[5] as a state and writes a command back.
  const std::array<double, 5> message{1.0, 2.0, 3.0, 4.0, 5.0};
  const DynamicStated state = Eigen::Map<const DynamicStated>(message.data());
  CHECK(state == DynamicStated(1.0, 2.0, 3.0, 4.0, 5.0));
  std::array<double, 2> out{};
  Eigen::Map<Wrenchd>(out.data()) = Wrenchd(7.0, -8.0);
  CHECK(out[0] == 7.0);
  CHECK(out[1] == -8.0);
}
