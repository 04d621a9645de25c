// Where the studies' runs start: one seeded generator per run, and the start families. Start k
// of a study is a function of the seed and k alone, so shards and threads agree on it. The goal
// is the origin with heading 0; every start is at rest.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/state.hpp"

namespace studies {

constexpr double kPi = EIGEN_PI;  // the one pi of the studies

/// The generator of run @p index of a study seeded with @p seed; a run draws its start from it
/// first, then whatever else it needs (robustness: the model error and the noise).
inline std::mt19937_64 run_generator(unsigned long seed, long index) {
  std::seed_seq seq{seed, static_cast<unsigned long>(index)};
  return std::mt19937_64(seq);
}

/// The start families of `compare` (`robustness` and `sweep` draw theirs below):
///   disc:    area-uniform over the disc of radius 10 m, any heading;
///   near:    0.02-0.5 m, area-uniform over the annulus, any heading;
///   lateral: beside the goal at its heading, x = 0, theta = 0, |y| uniform in 0.001-1 m (the
///            paper's parking problem), either side;
///   far:     20-50 m, area-uniform over the annulus, any heading;
///   away:    as disc, facing away from the goal's heading (theta within 45 degrees of pi).
/// The range (radius_min, radius_max) replaces the family's distances (lateral: of |y|).
struct StartFamily {
  std::string name = "disc";
  double radius_min = 0, radius_max = 10;  // [m]

  /// The family called @p name with its own range; an unknown name gives the disc.
  static StartFamily named(const std::string& name) {
    StartFamily f;
    f.name = name;
    if (name == "near") f.radius_min = 0.02, f.radius_max = 0.5;
    if (name == "lateral") f.radius_min = 0.001, f.radius_max = 1.0;
    if (name == "far") f.radius_min = 20.0, f.radius_max = 50.0;
    return f;
  }

  /// The names, in the order `--help` lists them.
  static std::vector<std::string> names() { return {"disc", "near", "lateral", "far", "away"}; }

  /// One start drawn from @p gen (the same draws in the same order for a given family).
  unicycle_control::Posed draw(std::mt19937_64& gen) const {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double r0 = radius_min, r1 = radius_max;
    if (name == "lateral") {
      const double offset = r0 + (r1 - r0) * unit(gen);
      return {0.0, unit(gen) < 0.5 ? -offset : offset, 0.0};
    }
    const double radius = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * unit(gen));
    const double bearing = 2 * kPi * unit(gen);
    const double heading = name == "away" ? kPi + (unit(gen) - 0.5) * kPi / 2 : 2 * kPi * unit(gen);
    return {radius * std::cos(bearing), radius * std::sin(bearing),
            unicycle_control::wrap_angle(heading)};
  }
};

/// `robustness`: area-uniform over the disc of radius @p radius, any heading. The distribution
/// of StartFamily "disc", drawn as radius sqrt(u) where the family draws sqrt(radius^2 u): the
/// two differ in the last bit, which changes the runs that diverge, so each study keeps the draw
/// its published results were made with.
inline unicycle_control::Posed disc_start(std::mt19937_64& gen, double radius) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = radius * std::sqrt(unit(gen));
  const double bearing = 2 * kPi * unit(gen);
  return {r * std::cos(bearing), r * std::sin(bearing),
          unicycle_control::wrap_angle(2 * kPi * unit(gen))};
}

/// `sweep --random`: uniform over the square [-range, range]^2, heading uniform in [-pi, pi).
inline unicycle_control::Posed square_start(std::mt19937_64& gen, double range) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double x = range * u(gen), y = range * u(gen);
  return {x, y, kPi * u(gen)};
}

/// `sweep --grid`: start @p k of nx x ny positions on [-range, range]^2 (x fastest) times nth
/// headings on [-pi, pi) (heading 0 if nth = 1).
inline unicycle_control::Posed grid_start(long k, long nx, long ny, long nth, double range) {
  const long ix = k % nx, iy = (k / nx) % ny, ith = k / (nx * ny);
  const auto axis = [&](long i, long n) {
    return n == 1 ? 0.0 : -range + 2 * range * static_cast<double>(i) / static_cast<double>(n - 1);
  };
  const double heading =
      nth == 1 ? 0.0 : -kPi + 2 * kPi * static_cast<double>(ith) / static_cast<double>(nth);
  return {axis(ix, nx), axis(iy, ny), heading};
}

}  // namespace studies
