// Sweeps at scale: N independent closed-loop parking simulations (start poses on a grid or at
// random, seeded) across all cores with std::thread, a progress bar on the terminal, and
// --shard i/n so that a Slurm job array or GNU parallel can split one study across machines;
// `sweep merge` joins the shards' CSV files. examples/plot_sweep.py renders the outcome map.
//
//   sweep run [--grid NX,NY,NTH | --random N] [--range R] [--seed S] [--controller C]
//             [--duration T] [--threads K] [--shard i/n] [--output FILE] [--progress auto|on|off]
//   sweep merge OUTPUT INPUT...
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr const char* kHeader =
    "index,x0,y0,theta0,reached,settling_time,switches,final_distance,final_heading";

constexpr const char* kUsage = R"(usage: sweep run [options]
       sweep merge OUTPUT INPUT...

sweep run simulates the dynamic unicycle (Table 1) parking at the origin from each start pose,
at rest, for --duration seconds (continuous control, RK4 at 1 ms), and writes one CSV row per
start pose. Start pose k is a function of k and the flags only, so shards agree on it.

options of run:
  --grid NX,NY,NTH   NX x NY positions on [-R, R]^2 times NTH headings on [-pi, pi)
                     (default: 41,41,1, heading 0)
  --random N         N poses uniform on [-R, R]^2 with any heading, seeded
  --range R          half-width of the square of start positions [m] > 0    (default: 5)
  --seed S           seed of --random                                     (default: 1)
  --controller C     dynamic | kinematic (velocity-tracked)               (default: dynamic)
  --duration T       simulated time per run [s] > 0                       (default: 60)
  --threads K        worker threads >= 1                                  (default: all cores)
  --shard i/n        run only poses k with k mod n = i (0 <= i < n)       (default: 0/1)
  --output FILE      CSV output (default: standard output)
  --progress P       auto (on a terminal) | on | off                      (default: auto)

A run counts as reached when its pose is within 1 cm and 1 degree of the goal from some time on
to the end; settling_time is that time (-1 if not reached).

sweep merge OUTPUT INPUT... joins shard outputs into one CSV sorted by index, and fails if an
index is missing or appears twice.
)";

struct RunOptions {
  long nx = 41, ny = 41, nth = 1;
  long random = 0;  // > 0: random poses instead of the grid
  double range = 5;
  unsigned long seed = 1;
  bool dynamic = true;
  double duration = 60;
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  long shard = 0, shards = 1;
  std::string output;
  int progress = -1;  // -1 auto, 0 off, 1 on
  long total() const { return random > 0 ? random : nx * ny * nth; }
};

long parse_whole(const std::string& flag, const std::string& text, double min, double max) {
  const double v = cli::parse_number(flag, text);
  if (v != std::floor(v) || v < min || v > max) {
    cli::fail(flag + ": expected a whole number in [" + std::to_string(static_cast<long>(min)) +
              ", " + std::to_string(static_cast<long>(max)) + "], got '" + text + "'");
  }
  return static_cast<long>(v);
}

RunOptions parse_run(int argc, char** argv) {
  RunOptions o;
  cli::parse_flags(argc, argv, 2, kUsage, [&](const std::string& flag, const std::string& value) {
    if (flag == "--grid") {
      const std::vector<double> g = cli::parse_triple(flag, value);
      for (double v : g) {
        if (v != std::floor(v) || v < 1 || v > 100000)
          cli::fail("--grid: expected whole numbers >= 1");
      }
      o.nx = static_cast<long>(g[0]);
      o.ny = static_cast<long>(g[1]);
      o.nth = static_cast<long>(g[2]);
      o.random = 0;
    } else if (flag == "--random") {
      o.random = parse_whole(flag, value, 1, 1e10);
    } else if (flag == "--range") {
      o.range = cli::parse_positive(flag, value);
    } else if (flag == "--seed") {
      o.seed = static_cast<unsigned long>(parse_whole(flag, value, 0, 1e15));
    } else if (flag == "--controller") {
      if (value != "dynamic" && value != "kinematic") {
        cli::fail("--controller: expected dynamic or kinematic, got '" + value + "'");
      }
      o.dynamic = value == "dynamic";
    } else if (flag == "--duration") {
      o.duration = cli::parse_positive(flag, value);
    } else if (flag == "--threads") {
      o.threads = static_cast<unsigned>(parse_whole(flag, value, 1, 1024));
    } else if (flag == "--shard") {
      const std::size_t slash = value.find('/');
      if (slash == std::string::npos) cli::fail("--shard: expected i/n, got '" + value + "'");
      o.shards = parse_whole(flag, value.substr(slash + 1), 1, 1e9);
      o.shard = parse_whole(flag, value.substr(0, slash), 0, static_cast<double>(o.shards - 1));
    } else if (flag == "--output") {
      o.output = value;
    } else if (flag == "--progress") {
      if (value == "auto") {
        o.progress = -1;
      } else if (value == "on" || value == "off") {
        o.progress = value == "on" ? 1 : 0;
      } else {
        cli::fail("--progress: expected auto, on or off, got '" + value + "'");
      }
    } else {
      return false;
    }
    return true;
  });
  return o;
}

uc::Posed start_pose(const RunOptions& o, long k) {
  if (o.random > 0) {
    std::seed_seq seq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(k)};
    std::mt19937_64 gen(seq);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x = o.range * u(gen), y = o.range * u(gen);
    return {x, y, kPi * u(gen)};
  }
  const long ix = k % o.nx, iy = (k / o.nx) % o.ny, ith = k / (o.nx * o.ny);
  const auto axis = [&](long i, long n) {
    return n == 1 ? 0.0
                  : -o.range + 2 * o.range * static_cast<double>(i) / static_cast<double>(n - 1);
  };
  const double heading =
      o.nth == 1 ? 0.0 : -kPi + 2 * kPi * static_cast<double>(ith) / static_cast<double>(o.nth);
  return {axis(ix, o.nx), axis(iy, o.ny), heading};
}

struct Outcome {
  long index;
  uc::Posed start;
  bool reached;
  double settling_time;
  int switches;
  double final_distance;
  double final_heading;
};

template <typename Controller>
Outcome simulate_one(const RunOptions& o, const Controller& controller, long k) {
  const double dt = 1e-3;
  const uc::DynamicModeld model;
  Outcome out{k, start_pose(o, k), false, -1, 0, 0, 0};
  uc::DynamicStated s;
  s << out.start, 0.0, 0.0;
  const long steps = std::lround(o.duration / dt);
  uc::Law law = controller.compute(s).law;
  const uc::GoalTolerance<double> goal;  // 1 cm and 1 degree
  bool inside = false;
  for (long i = 0; i < steps; ++i) {
    const auto step = uc::closed_loop_step(model, controller, s, static_cast<double>(i) * dt, dt);
    if (i > 0 && step.output.law != law) ++out.switches;
    law = step.output.law;
    s = step.next;
    const bool within = goal.contains(uc::Posed(s.head<3>()));
    if (within && !inside) out.settling_time = static_cast<double>(i + 1) * dt;
    inside = within;
  }
  out.reached = inside;
  if (!inside) out.settling_time = -1;
  out.final_distance = s.head<2>().norm();
  out.final_heading = std::abs(uc::wrap_angle(s[2]));
  return out;
}

std::string row(const Outcome& r) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%ld,%.9g,%.9g,%.9g,%d,%.4f,%d,%.6g,%.6g", r.index,
                r.start[0], r.start[1], r.start[2], r.reached ? 1 : 0, r.settling_time, r.switches,
                r.final_distance, r.final_heading);
  return buffer;
}

void draw_progress(long done, long total, double seconds) {
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
  std::fprintf(stderr, "\r[%s%s] %3ld%% %ld/%ld  %.1f sims/s  ETA %.0f s ",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
               total > 0 ? 100 * done / total : 100, done, total, rate, eta);
  std::fflush(stderr);
}

int run(const RunOptions& o) {
  std::vector<long> indices;
  for (long k = o.shard; k < o.total(); k += o.shards) indices.push_back(k);
  std::vector<Outcome> results(indices.size());
  const bool progress = o.progress == 1 || (o.progress == -1 && isatty(STDERR_FILENO));
  std::atomic<long> next{0}, done{0};
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const uc::DynamicControllerd dynamic;
  const uc::TrackedKinematicControllerd kinematic;
  const auto worker = [&] {
    for (long i = next++; i < static_cast<long>(indices.size()); i = next++) {
      const long k = indices[static_cast<std::size_t>(i)];
      results[static_cast<std::size_t>(i)] =
          o.dynamic ? simulate_one(o, dynamic, k) : simulate_one(o, kinematic, k);
      ++done;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < o.threads; ++t) pool.emplace_back(worker);
  std::thread reporter;
  std::atomic<bool> finished{false};
  if (progress) {
    reporter = std::thread([&] {
      while (!finished) {
        draw_progress(done, static_cast<long>(indices.size()), seconds());
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
  }
  worker();
  for (auto& t : pool) t.join();
  finished = true;
  if (reporter.joinable()) reporter.join();
  const double elapsed = seconds();
  if (progress) {
    draw_progress(done, static_cast<long>(indices.size()), elapsed);
    std::fprintf(stderr, "\n");
  }

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) cli::fail("--output: cannot open '" + o.output + "' for writing");
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  out << kHeader << '\n';
  long reached = 0;
  for (const Outcome& r : results) {
    out << row(r) << '\n';
    reached += r.reached ? 1 : 0;
  }
  out.flush();
  if (!out) cli::fail("writing the output failed");
  std::fprintf(stderr,
               "shard %ld/%ld: %zu simulations (%g s each) in %.2f s with %u threads: %.1f "
               "simulations/s; %ld reached the goal\n",
               o.shard, o.shards, results.size(), o.duration, elapsed, o.threads,
               static_cast<double>(results.size()) / elapsed, reached);
  return 0;
}

int merge(int argc, char** argv) {
  if (argc < 4) cli::fail("merge: expected OUTPUT INPUT...");
  std::vector<std::pair<long, std::string>> rows;
  for (int i = 3; i < argc; ++i) {
    std::ifstream in(argv[i]);
    if (!in) cli::fail(std::string("merge: cannot read '") + argv[i] + "'");
    std::string line;
    if (!std::getline(in, line) || line != kHeader) {
      cli::fail(std::string("merge: '") + argv[i] + "' is not a sweep output (header differs)");
    }
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const std::string index = line.substr(0, line.find(','));
      std::size_t used = 0;
      long k = -1;
      try {
        k = std::stol(index, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != index.size() || k < 0) {
        cli::fail("merge: bad index '" + index + "' in " + argv[i]);
      }
      rows.emplace_back(k, line);
    }
  }
  std::sort(rows.begin(), rows.end());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].first != static_cast<long>(i)) {
      cli::fail("merge: index " + std::to_string(i) +
                (rows[i].first < static_cast<long>(i) ? " appears twice" : " is missing"));
    }
  }
  std::ofstream out(argv[2]);
  if (!out) cli::fail(std::string("merge: cannot write '") + argv[2] + "'");
  out << kHeader << '\n';
  for (const auto& r : rows) out << r.second << '\n';
  std::fprintf(stderr, "merged %zu rows from %d files into %s\n", rows.size(), argc - 3, argv[2]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  cli::program() = "sweep";
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  if (argc < 2) cli::fail("expected a command: run or merge");
  const std::string command = argv[1];
  try {
    if (command == "run") return run(parse_run(argc, argv));
    if (command == "merge") return merge(argc, argv);
  } catch (const std::exception& e) {  // e.g. a malformed row given to merge
    cli::fail(command + ": " + e.what());
  }
  cli::fail("unknown command '" + command + "' (expected run or merge)");
}
