#include "app/eval/eval_table.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "app/eval/quantities.hpp"
#include "app/io/scene_source.hpp"

namespace kinviz {
namespace {

std::string table(const Scene& scene, const std::vector<double>& times, TableFormat format) {
  std::FILE* f = std::tmpfile();
  EXPECT_NE(f, nullptr);
  writeEvalTable(scene, 0, false, times, format, f);
  std::rewind(f);
  std::string out;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  std::fclose(f);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

TEST(EvalTable, CsvHasAHeaderAndOneRowPerInstantWithTheSingleInstantValues) {
  const Scene scene = loadScene("spatial_arm");
  const std::vector<double> times = {0.0, 0.5, 1.0, 0.25};
  const std::vector<std::string> rows = lines(table(scene, times, TableFormat::Csv));
  ASSERT_EQ(rows.size(), times.size() + 1);
  QuantitySet q(scene);
  std::string header;
  q.appendCsvHeader(header);
  EXPECT_EQ(rows[0] + "\n", header);
  for (std::size_t k = 0; k < times.size(); ++k) {
    // Each row equals the row of a fresh evaluation at that time alone (order-independent).
    QuantitySet alone(scene);
    std::vector<double> values;
    alone.evaluate(times[k], values);
    std::string row;
    alone.appendCsvRow(row, values);
    EXPECT_EQ(rows[k + 1] + "\n", row) << "t = " << times[k];
  }
}

TEST(EvalTable, JsonLinesAreTheEvalJsonObjectsOnePerLine) {
  const Scene scene = loadScene("four_bar");
  const std::vector<double> times = {0.0, 0.1, 0.2};
  const std::vector<std::string> rows = lines(table(scene, times, TableFormat::JsonLines));
  ASSERT_EQ(rows.size(), times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    QuantitySet alone(scene);
    std::vector<double> values;
    alone.evaluate(times[k], values);
    std::string line;
    alone.appendJson(line, values, false);
    EXPECT_EQ(rows[k] + "\n", line);
    EXPECT_EQ(rows[k].rfind("{\"scene\": \"four_bar\", \"time\": ", 0), 0u);
  }
}

}  // namespace
}  // namespace kinviz
