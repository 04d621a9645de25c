// The examples' command lines, on CLI11 (Debian's libcli11-dev): typed flags, `--flag value` and
// `--flag=value`, --help and --version on every tool, and one error convention: a message naming
// the flag on stderr and exit status 2, never a crash or a silent default. What CLI11 does not
// have is here: numbers parsed strictly (the whole text, finite: CLI11 alone accepts "nan" and
// "1e400" for a double), and comma-separated tuples.
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "unicycle_control/version.hpp"

namespace cli {

/// The program name used in messages; set by make_app().
inline std::string& program() {
  static std::string name = "example";
  return name;
}

/// An error found after parsing (a combination of flags, a file that will not open): the same
/// convention as a parse error.
[[noreturn]] inline void fail(const std::string& message) {
  std::cerr << program() << ": " << message << "\n(run with --help for usage)\n";
  std::exit(2);
}

/// @p text as a finite double, or a CLI::ValidationError naming @p flag.
inline double parse_number(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    throw CLI::ValidationError(flag, "'" + text + "' is not a finite number");
  }
  return value;
}

/// Comma-separated finite numbers, exactly @p count of them (0: any number, at least one).
inline std::vector<double> parse_list(const std::string& flag, const std::string& text,
                                      std::size_t count = 0) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    values.push_back(parse_number(flag, text.substr(begin, comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (count > 0 && values.size() != count) {
    throw CLI::ValidationError(
        flag, "expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

/// @p value as printf's %g writes it.
inline std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

/// @p value is a whole number in [min, max], else a CLI::ValidationError naming @p flag.
inline long whole(const std::string& flag, double value, double min, double max) {
  if (value != std::floor(value) || value < min || value > max) {
    throw CLI::ValidationError(
        flag, "expected a whole number in [" + std::to_string(static_cast<long>(min)) + ", " +
                  std::to_string(static_cast<long>(max)) + "], got " + std::to_string(value));
  }
  return static_cast<long>(value);
}

/// A --shard i/n flag: run only items k with k mod n = i, 0 <= i < n <= @p max_shards.
inline CLI::Option* add_shard(CLI::App& app, long& shard, long& shards, double max_shards,
                              const std::string& help) {
  return app
      .add_option_function<std::string>(
          "--shard",
          [&shard, &shards, max_shards](const std::string& text) {
            const std::size_t slash = text.find('/');
            if (slash == std::string::npos) {
              throw CLI::ValidationError("--shard", "expected i/n, got '" + text + "'");
            }
            shards =
                whole("--shard", parse_number("--shard", text.substr(slash + 1)), 1, max_shards);
            shard = whole("--shard", parse_number("--shard", text.substr(0, slash)), 0,
                          static_cast<double>(shards - 1));
          },
          help)
      ->type_name("I/N");
}

/// A CLI11 check: the text is a finite number with @p predicate true, @p what otherwise.
template <typename Predicate>
CLI::Validator number(Predicate predicate, const std::string& what) {
  return CLI::Validator(
      [predicate, what](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
            !std::isfinite(value)) {
          return "'" + text + "' is not a finite number";
        }
        return predicate(value) ? std::string() : what + ", got " + text;
      },
      "");
}

/// A finite number.
inline CLI::Validator finite() {
  return number([](double) { return true; }, "");
}
/// A finite number > 0.
inline CLI::Validator positive() {
  return number([](double v) { return v > 0; }, "must be > 0");
}
/// A finite number >= 0.
inline CLI::Validator non_negative() {
  return number([](double v) { return v >= 0; }, "must be >= 0");
}
/// A whole number in [min, max].
inline CLI::Validator whole_number(double min, double max) {
  return number([min, max](double v) { return v == std::floor(v) && v >= min && v <= max; },
                "expected a whole number in [" + std::to_string(static_cast<long>(min)) + ", " +
                    std::to_string(static_cast<long>(max)) + "]");
}

/// An app named @p name with --version; @p footer follows the generated option list in --help.
inline void setup(CLI::App& app, const std::string& name, const std::string& footer = "") {
  program() = name;
  app.name(name);
  app.set_version_flag("--version", std::string(name) + " (unicycle_control " +
                                        UNICYCLE_CONTROL_VERSION_STRING + ")");
  if (!footer.empty()) app.footer(footer);
  app.get_formatter()->column_width(34);
}

/// Parses argv: --help and --version print and exit 0; any error prints
/// "<program>: <message naming the flag>" and exits 2.
inline void parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::exit(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    std::exit(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    std::exit(app.exit(e));
  } catch (const CLI::ParseError& e) {
    fail(e.what());
  }
}

}  // namespace cli
