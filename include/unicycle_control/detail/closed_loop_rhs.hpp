/// @file
/// @brief The right-hand sides closed_loop_step() hands to rk4_step(), and the test for whether a
/// model and a controller can share one HeadingTrig per stage.
#pragma once

#include <type_traits>
#include <utility>

#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control::detail {

// The closed loop's right-hand side with the law held. Classes rather than lambdas so that they
// can be force-inlined into the RK4 stages.
template <typename Model, typename Controller>
struct HeldLawRhs {
  using State = typename Model::State;
  const Model& model;
  const Controller& controller;
  Law law;
  UNICYCLE_CONTROL_INLINE State operator()(const typename State::Scalar& /*t*/,
                                           const State& s) const {
    return model.derivative(s, controller.command(s, law));
  }
};

// As HeldLawRhs, with one sin/cos per step: each stage's heading is within c h θ̇ of the step's
// first, whose sine and cosine it reaches by HeadingTrig::near().
template <typename Model, typename Controller>
struct HeldLawSharedHeadingRhs {
  using State = typename Model::State;
  const Model& model;
  const Controller& controller;
  Law law;
  HeadingTrig<typename State::Scalar> first;
  UNICYCLE_CONTROL_INLINE State operator()(const typename State::Scalar& /*t*/,
                                           const State& s) const {
    const HeadingTrig<typename State::Scalar> heading = first.near(s[state_index::kTheta]);
    return model.derivative(s, controller.command(s, law, heading), heading);
  }
};

// Whether the model and the controller take a caller's HeadingTrig (the library's do).
template <typename Model, typename Controller, typename = void>
struct SharesHeading : std::false_type {};
template <typename Model, typename Controller>
struct SharesHeading<
    Model, Controller,
    std::void_t<decltype(std::declval<const Model&>().derivative(
                    std::declval<const typename Model::State&>(),
                    std::declval<const typename Model::Input&>(),
                    std::declval<const HeadingTrig<typename Model::State::Scalar>&>())),
                decltype(std::declval<const Controller&>().compute(
                    std::declval<const typename Model::State&>(),
                    std::declval<const HeadingTrig<typename Model::State::Scalar>&>())),
                decltype(std::declval<const Controller&>().command(
                    std::declval<const typename Model::State&>(), Law::kInvariant,
                    std::declval<const HeadingTrig<typename Model::State::Scalar>&>()))>>
    : std::true_type {};

}  // namespace unicycle_control::detail
