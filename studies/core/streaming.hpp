// What the studies (sweep, robustness, compare) share so that their memory does not grow with
// the number of runs: runs on a thread pool handed on in index order through a window of
// results, percentiles of printed values kept as counts per printed value, and output files
// that appear only once complete.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"

namespace streaming {

/// A progress bar on stderr, redrawn every 200 ms from its own thread while `done` counts up to
/// `total` (sweep and compare); nothing at all when not enabled. finish() draws the last state.
class ProgressBar {
 public:
  ProgressBar(bool enabled, long total, const std::atomic<long>& done, const char* unit)
      : enabled_(enabled), total_(total), done_(done), unit_(unit) {
    if (!enabled_) return;
    thread_ = std::thread([this] {
      while (!finished_) {
        draw();
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { stop(); }

  void finish() {
    if (!enabled_ || !stop()) return;
    draw();
    std::fprintf(stderr, "\n");
  }

 private:
  bool stop() {
    if (!thread_.joinable()) return false;
    finished_ = true;
    thread_.join();
    return true;
  }

  void draw() const {
    const int width = 30;
    const long done = done_;
    const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : width;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    std::fprintf(stderr, "\r[%s%s] %3ld%% %ld/%ld %s  %.1f/s  ETA %.0f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                 total_ > 0 ? 100 * done / total_ : 100, done, total_, unit_, rate, eta);
    std::fflush(stderr);
  }

  bool enabled_;
  long total_;
  const std::atomic<long>& done_;
  const char* unit_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

/// Runs `run(i)` for i = 0 .. count-1 on `threads` threads and calls `sink(i, result)` for each
/// in order of i, from one thread at a time. At most 64 results per thread wait for their turn:
/// a run is started only when its slot in the window is free, so memory is bounded by the
/// thread count, whatever `count` is. `done` counts finished runs (for a progress bar). A run
/// that throws stops the others from starting and its exception is rethrown here, on the
/// caller's thread.
template <typename Result, typename Run, typename Sink>
void ordered_parallel(long count, unsigned threads, const Run& run, const Sink& sink,
                      std::atomic<long>& done) {
  const long window = 64 * static_cast<long>(threads);
  std::vector<std::optional<Result>> slots(static_cast<std::size_t>(window));
  std::mutex mutex;
  std::condition_variable free_slot;
  long next = 0, written = 0;
  std::exception_ptr error;  // the first run's exception: no run starts after it
  const auto work = [&] {
    for (;;) {
      long i = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        free_slot.wait(lock, [&] { return next >= count || next < written + window; });
        if (next >= count) return;
        i = next++;
      }
      Result result = run(i);
      {
        std::lock_guard<std::mutex> lock(mutex);
        slots[static_cast<std::size_t>(i % window)] = std::move(result);
        for (auto* slot = &slots[static_cast<std::size_t>(written % window)];
             written < count && slot->has_value();
             slot = &slots[static_cast<std::size_t>(written % window)]) {
          sink(written, **slot);
          slot->reset();
          ++written;
        }
      }
      ++done;
      free_slot.notify_all();
    }
  };
  const auto worker = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      next = count;
      free_slot.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

/// Nearest-rank percentiles of values as they are printed with one printf format: the values
/// are kept as counts per printed value. Printing is monotone, so the p-th percentile of the
/// printed values is the printed p-th percentile of the values: the same bytes as sorting them
/// all, in memory bounded by the number of distinct printed values, not by the runs.
class PrintedQuantiles {
 public:
  explicit PrintedQuantiles(const char* format) : format_(format) {}

  void add(double value) {
    char text[512];  // "%.1f" of 1e300 has 302 characters
    std::snprintf(text, sizeof text, format_, value);
    ++counts_[std::strtod(text, nullptr)];
    ++size_;
  }

  /// The p-th percentile (nearest rank) of the added values, as printed; 0 if none.
  double percentile(double p) const {
    if (size_ == 0) return 0;
    const double scaled = p / 100 * static_cast<double>(size_);
    long rank = static_cast<long>(scaled);
    if (static_cast<double>(rank) < scaled) ++rank;  // ceil
    rank = std::max(1L, std::min(rank, size_));
    long seen = 0;
    for (const auto& [value, count] : counts_) {
      seen += count;
      if (seen >= rank) return value;
    }
    return std::prev(counts_.end())->first;
  }

  long size() const { return size_; }

 private:
  const char* format_;
  std::map<double, long> counts_;
  long size_ = 0;
};

/// An output file written as `<path>.partial` and renamed to `path` by commit(): a run that
/// fails or is interrupted leaves no half-written `path` (the partial file is removed when the
/// object goes away uncommitted).
class AtomicFile {
 public:
  /// Exits with status 2 naming @p flag if the file cannot be opened.
  AtomicFile(std::string path, const std::string& flag)
      : path_(std::move(path)), partial_(path_ + ".partial"), flag_(flag) {
    out_.open(partial_);
    if (!out_) cli::fail(flag_ + ": cannot open '" + path_ + "' for writing");
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::remove(partial_.c_str());
    }
  }

  std::ofstream& stream() { return out_; }

  /// Exits with status 2 naming the flag if writing failed.
  void commit() {
    out_.close();
    if (!out_ || std::rename(partial_.c_str(), path_.c_str()) != 0) {
      std::remove(partial_.c_str());
      committed_ = true;
      cli::fail(flag_ + ": cannot write '" + path_ + "'");
    }
    committed_ = true;
  }

 private:
  std::string path_, partial_, flag_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace streaming
