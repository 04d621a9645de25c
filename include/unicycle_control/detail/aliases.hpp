/// @file
/// @brief The `d` / `f` aliases of every public template on Scalar, written by one macro so that
/// their names cannot drift (tests/compile/check.py emit-aliases instantiates every one, so a
/// template without them fails the build).
#pragma once

// An alias pair per name needs token pasting, and Name is a template name that cannot be
// parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define UNICYCLE_CONTROL_SCALAR_ALIASES(Name) \
  using Name##d = Name<double>;               \
  using Name##f = Name<float>
// NOLINTEND(bugprone-macro-parentheses)
