// Sweeps at scale: N independent closed-loop parking simulations (start poses on a grid or at
// random, seeded) across all cores with std::thread, a progress bar on the terminal, and
// --shard i/n so that a Slurm job array or GNU parallel can split one study across machines;
// `sweep merge` joins the shards' CSV files. studies/plot_sweep.py renders the outcome map.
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
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/cli.hpp"
#include "core/outcome.hpp"
#include "core/starts.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr const char* kHeader =
    "index,x0,y0,theta0,reached,settling_time,switches,final_distance,final_heading";

constexpr const char* kDescription =
    R"(Parks the dynamic unicycle (Table 1) at the origin from many start poses, at rest.
  sweep run     simulates each start pose for --duration seconds (continuous control, RK4 at
                1 ms) and writes one CSV row per pose. Start pose k is a function of k and the
                flags only, so shards agree on it.
  sweep merge OUTPUT INPUT...  joins shard outputs into one CSV sorted by index, and fails if
                an index is missing or appears twice.)";

constexpr const char* kRunFooter =
    R"(A run counts as reached when its pose is within 1 cm and 1 degree of the goal from some time on
to the end; settling_time is that time (-1 if not reached).)";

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

void add_run_options(CLI::App& run, RunOptions& o) {
  run.add_option_function<std::string>(
         "--grid",
         [&o](const std::string& text) {
           const std::vector<double> g = cli::parse_list("--grid", text, 3);
           o.nx = cli::whole("--grid", g[0], 1, 100000);
           o.ny = cli::whole("--grid", g[1], 1, 100000);
           o.nth = cli::whole("--grid", g[2], 1, 100000);
           o.random = 0;
         },
         "NX x NY positions on [-R, R]^2 times NTH headings on [-pi, pi) (default: 41,41,1, "
         "heading 0)")
      ->type_name("NX,NY,NTH");
  run.add_option_function<double>(
         "--random", [&o](double n) { o.random = static_cast<long>(n); },
         "N poses uniform on [-R, R]^2 with any heading, seeded")
      ->check(cli::whole_number(1, 1e10))
      ->type_name("N");
  run.add_option("--range", o.range, "half-width of the square of start positions [m] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  run.add_option_function<double>(
         "--seed", [&o](double seed) { o.seed = static_cast<unsigned long>(seed); },
         "seed of --random (default: 1)")
      ->check(cli::whole_number(0, 1e15))
      ->type_name("N");
  run.add_option_function<std::string>(
         "--controller", [&o](const std::string& c) { o.dynamic = c == "dynamic"; },
         "dynamic | kinematic (velocity-tracked) (default: dynamic)")
      ->check(CLI::IsMember({"dynamic", "kinematic"}));
  run.add_option("--duration", o.duration, "simulated time per run [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  run.add_option_function<double>(
         "--threads", [&o](double k) { o.threads = static_cast<unsigned>(k); },
         "worker threads (default: all cores)")
      ->check(cli::whole_number(1, 1024))
      ->type_name("K");
  cli::add_shard(run, o.shard, o.shards, 1e9,
                 "run only poses k with k mod n = i (0 <= i < n) (default: 0/1)");
  run.add_option("--output", o.output, "CSV output (default: standard output)");
  run.add_option_function<std::string>(
         "--progress",
         [&o](const std::string& p) { o.progress = p == "auto" ? -1
                                                   : p == "on" ? 1
                                                               : 0; },
         "auto (on a terminal) | on | off (default: auto)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  run.footer(kRunFooter);
}

uc::Posed start_pose(const RunOptions& o, long k) {
  if (o.random > 0) {
    std::mt19937_64 gen = studies::run_generator(o.seed, k);
    return studies::square_start(gen, o.range);
  }
  return studies::grid_start(k, o.nx, o.ny, o.nth, o.range);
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
  studies::Reach reach;
  for (long i = 0; i < steps; ++i) {
    const auto step = uc::closed_loop_step(model, controller, s, static_cast<double>(i) * dt, dt);
    if (i > 0 && step.output.law != law) ++out.switches;
    law = step.output.law;
    s = step.next;
    reach.observe(static_cast<double>(i + 1) * dt, uc::Posed(s.head<3>()));
  }
  out.reached = reach.finish(uc::Posed(s.head<3>()));
  out.settling_time = reach.time();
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

int run(const RunOptions& o) {
  // Shard i/n runs poses k = i, i + n, ...: counted, not listed, so nothing grows with the total.
  const long count = o.shard < o.total() ? (o.total() - o.shard + o.shards - 1) / o.shards : 0;
  const bool progress = o.progress == 1 || (o.progress == -1 && isatty(STDERR_FILENO));
  std::atomic<long> done{0};
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const uc::DynamicControllerd dynamic;
  const uc::TrackedKinematicControllerd kinematic;
  std::optional<streaming::AtomicFile> file;
  if (!o.output.empty()) file.emplace(o.output, "--output");
  std::ostream& out = file ? static_cast<std::ostream&>(file->stream()) : std::cout;
  out << kHeader << '\n';
  streaming::ProgressBar bar(progress, count, done, "sims");
  long reached = 0;
  // Rows are written as they complete, in index order; at most 64 per thread wait in memory.
  streaming::ordered_parallel<Outcome>(
      count, o.threads,
      [&](long i) {
        const long k = o.shard + i * o.shards;
        return o.dynamic ? simulate_one(o, dynamic, k) : simulate_one(o, kinematic, k);
      },
      [&](long, const Outcome& r) {
        out << row(r) << '\n';
        reached += r.reached ? 1 : 0;
      },
      done);
  bar.finish();
  const double elapsed = seconds();
  out.flush();
  if (!out) throw std::runtime_error("writing the output failed");
  if (file) file->commit();
  std::fprintf(stderr,
               "shard %ld/%ld: %ld simulations (%g s each) in %.2f s with %u threads: %.1f "
               "simulations/s; %ld reached the goal\n",
               o.shard, o.shards, count, o.duration, elapsed, o.threads,
               static_cast<double>(count) / elapsed, reached);
  return 0;
}

// The index in the first column of a per-run CSV row. Merge errors are thrown, so that the
// output's partial file is removed on the way out; main() reports them and exits 2.
long row_index(const std::string& line, const std::string& input) {
  const std::string index = line.substr(0, line.find(','));
  std::size_t used = 0;
  long k = -1;
  try {
    k = std::stol(index, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != index.size() || k < 0) {
    std::string message = "bad index '";
    message.append(index).append("' in '").append(input).append("'");
    throw std::runtime_error(message);
  }
  return k;
}

int merge(const std::string& output, const std::vector<std::string>& inputs) {
  // Any of the examples' per-run CSVs whose first column is the run index (sweep's, compare's):
  // every input must have the first one's header. Each shard is in index order, so this is a
  // k-way merge holding one row per input, whatever the number of rows.
  struct Input {
    std::ifstream in;
    std::string line;
    long index = -1;
    bool next(const std::string& name) {
      while (std::getline(in, line)) {
        if (line.empty()) continue;
        const long k = row_index(line, name);
        if (index >= 0 && k <= index) {
          throw std::runtime_error("'" + name + "' is not in index order (row " +
                                   std::to_string(k) + " after " + std::to_string(index) + ")");
        }
        index = k;
        return true;
      }
      return false;
    }
  };
  std::vector<Input> files(inputs.size());
  std::string header;
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    files[f].in.open(inputs[f]);
    if (!files[f].in) throw std::runtime_error("cannot read '" + inputs[f] + "'");
    std::string line;
    if (!std::getline(files[f].in, line) || line.rfind("index,", 0) != 0 ||
        (!header.empty() && line != header)) {
      throw std::runtime_error("'" + inputs[f] +
                               "' is not a shard of the same output (header differs)");
    }
    header = line;
  }
  // (index, file) of each input's current row, smallest first.
  std::vector<std::pair<long, std::size_t>> heads;
  for (std::size_t f = 0; f < files.size(); ++f) {
    if (files[f].next(inputs[f])) heads.emplace_back(files[f].index, f);
  }
  const auto later = [](const auto& a, const auto& b) { return a > b; };
  std::make_heap(heads.begin(), heads.end(), later);
  streaming::AtomicFile out_file(output, "merge: OUTPUT");
  std::ofstream& out = out_file.stream();
  out << header << '\n';
  long expected = 0;
  while (!heads.empty()) {
    std::pop_heap(heads.begin(), heads.end(), later);
    const auto [k, f] = heads.back();
    heads.pop_back();
    if (k != expected) {
      throw std::runtime_error("index " + std::to_string(expected) +
                               (k < expected ? " appears twice" : " is missing"));
    }
    out << files[f].line << '\n';
    ++expected;
    if (files[f].next(inputs[f])) {
      heads.emplace_back(files[f].index, f);
      std::push_heap(heads.begin(), heads.end(), later);
    }
  }
  out_file.commit();
  std::fprintf(stderr, "merged %ld rows from %zu files into %s\n", expected, inputs.size(),
               output.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string command = "sweep";
  try {
    CLI::App app(kDescription);
    cli::setup(app, "sweep");
    app.require_subcommand(1);
    RunOptions run_options;
    CLI::App* run_command =
        app.add_subcommand("run", "simulate every start pose, one CSV row each");
    add_run_options(*run_command, run_options);
    std::string output;
    std::vector<std::string> inputs;
    CLI::App* merge_command = app.add_subcommand("merge", "join shard outputs into one CSV");
    merge_command->add_option("OUTPUT", output, "merged CSV")->required();
    merge_command->add_option("INPUT", inputs, "shard outputs")->required();
    cli::parse(app, argc, argv);
    command = run_command->parsed() ? "run" : "merge";
    if (run_command->parsed()) return run(run_options);
    return merge(output, inputs);
  } catch (const std::exception& e) {  // e.g. a malformed row given to merge
    cli::fail(command + ": " + e.what());
  }
}
