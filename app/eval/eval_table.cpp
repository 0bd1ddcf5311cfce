#include "app/eval/eval_table.hpp"

#include <stdexcept>
#include <string>

#include <unistd.h>

#include "app/cli/progress.hpp"
#include "app/eval/quantities.hpp"

namespace kinviz {

namespace {

void flush(std::string& buffer, std::FILE* out) {
  if (!buffer.empty() && std::fwrite(buffer.data(), 1, buffer.size(), out) != buffer.size())
    throw std::runtime_error("writing the table fails (disk full or closed pipe?)");
  buffer.clear();
}

}  // namespace

void writeEvalTable(const Scene& scene, int in, bool in_given, const std::vector<double>& times,
                    TableFormat format, std::FILE* out, JacobianTarget jacobian,
                    TermsRequest terms) {
  QuantitySet quantities(scene, in, in_given, jacobian, terms);
  std::vector<double> values;
  std::string buffer;
  constexpr std::size_t kChunk = 1 << 20;
  buffer.reserve(2 * kChunk);
  if (format == TableFormat::Csv) quantities.appendCsvHeader(buffer);
  const int total = int(times.size());
  // The bar only for tables that take a noticeable time; it redraws at most 10 times a second.
  ProgressBar progress(total, stderr, total >= 10000 && ::isatty(STDERR_FILENO) == 1);
  for (int k = 0; k < total; ++k) {
    quantities.evaluate(times[std::size_t(k)], values);
    if (format == TableFormat::Csv) {
      quantities.appendCsvRow(buffer, values);
    } else {
      quantities.appendJson(buffer, values, false);
    }
    if (buffer.size() >= kChunk) {
      flush(buffer, out);
      progress.update(k + 1);
    }
  }
  flush(buffer, out);
  if (std::fflush(out) != 0) throw std::runtime_error("writing the table fails");
  progress.finish();
}

}  // namespace kinviz
