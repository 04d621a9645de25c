/// @file
/// @brief The `d` / `f` aliases of every public template on Scalar, written by one macro so that
/// their names cannot drift (tests/check_aliases.py fails when a template has none).
#pragma once

// An alias pair per name needs token pasting, and Name is a template name that cannot be
// parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define UNICYCLE_CONTROL_SCALAR_ALIASES(Name) \
  using Name##d = Name<double>;               \
  using Name##f = Name<float>
// NOLINTEND(bugprone-macro-parentheses)
