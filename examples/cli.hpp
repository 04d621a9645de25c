// Strict command-line value parsing shared by the examples: a bad value is a message on stderr
// and exit status 2, never a crash or a silent default.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace cli {

/// The program name used in messages; set once at the top of main().
inline std::string& program() {
  static std::string name = "example";
  return name;
}

[[noreturn]] inline void fail(const std::string& message) {
  std::cerr << program() << ": " << message << "\n(run with --help for usage)\n";
  std::exit(2);
}

inline double parse_number(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    fail(flag + ": '" + text + "' is not a finite number");
  }
  return value;
}

inline double parse_positive(const std::string& flag, const std::string& text) {
  const double value = parse_number(flag, text);
  if (!(value > 0)) fail(flag + ": must be > 0, got " + text);
  return value;
}

inline double parse_non_negative(const std::string& flag, const std::string& text) {
  const double value = parse_number(flag, text);
  if (value < 0) fail(flag + ": must be >= 0, got " + text);
  return value;
}

inline std::vector<double> parse_list(const std::string& flag, const std::string& text) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    values.push_back(parse_number(flag, text.substr(begin, comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return values;
}

/// Three comma-separated numbers, e.g. a pose "x,y,theta".
inline std::vector<double> parse_triple(const std::string& flag, const std::string& text) {
  const std::vector<double> values = parse_list(flag, text);
  if (values.size() != 3) fail(flag + ": expected three numbers a,b,c, got '" + text + "'");
  return values;
}

/// Walks "--flag value" pairs from argv[first] on: --help / -h prints @p usage and exits 0, a
/// flag without a value or one that @p handle does not know (returns false) is an error.
template <typename Handler>
void parse_flags(int argc, char** argv, int first, const char* usage, Handler&& handle) {
  for (int i = first; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << usage;
      std::exit(0);
    }
    if (i + 1 >= argc) fail("unknown flag or missing value: " + flag);
    const std::string value = argv[++i];
    if (!handle(flag, value)) fail("unknown flag: " + flag);
  }
}

}  // namespace cli
