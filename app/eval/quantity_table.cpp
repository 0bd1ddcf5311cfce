#include "app/eval/quantity_table.hpp"

#include <algorithm>
#include <exception>
#include <thread>

namespace kinviz {

namespace {

/// Below this many instants a second thread costs more than it saves.
constexpr std::size_t kRowsPerThread = 4096;

void evaluateRows(const Scene& scene, int in_frame, bool in_given, const std::vector<double>& times,
                  std::size_t begin, std::size_t end, double* cells) {
  QuantitySet set(scene, in_frame, in_given);
  const std::vector<QuantityColumn>& columns = set.columns();
  const std::size_t width = columns.size();
  std::vector<double> values;
  for (std::size_t k = begin; k < end; ++k) {
    set.evaluate(times[k], values);
    double* row = cells + k * width;
    for (std::size_t c = 0; c < width; ++c) row[c] = values[std::size_t(columns[c].slot)];
  }
}

}  // namespace

bool evaluatesEachInstantAlone(const Model& model) {
  if (!model.loops.empty() || !model.bases.empty()) return false;
  return std::none_of(model.coordinates.begin(), model.coordinates.end(), [](const Coordinate& c) {
    return c.kind == MotionKind::Solved || c.kind == MotionKind::Simulated ||
           c.kind == MotionKind::Flown;
  });
}

void evaluateTable(const Scene& scene, int in_frame, bool in_given,
                   const std::vector<double>& times, double* cells) {
  const std::size_t n = times.size();
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      evaluatesEachInstantAlone(scene.model) ? std::min(cores, n / kRowsPerThread) : 1;
  if (threads <= 1) {
    evaluateRows(scene, in_frame, in_given, times, 0, n, cells);
    return;
  }
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (std::size_t i = 1; i < threads; ++i)
    pool.emplace_back([&, i] {
      try {
        evaluateRows(scene, in_frame, in_given, times, n * i / threads, n * (i + 1) / threads,
                     cells);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  try {
    evaluateRows(scene, in_frame, in_given, times, 0, n / threads, cells);
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace kinviz
