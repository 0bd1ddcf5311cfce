#include "app/eval/quantities.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "app/io/scene_source.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz {
namespace {

// The JSON node a dotted column path names: object keys (a scene's names may contain dots, so
// the longest key that starts the rest of the path), x/y/z for the elements of vectors and
// rotations, 0, 1, ... for other arrays.
YAML::Node at(const YAML::Node& root, const std::string& path) {
  YAML::Node n = YAML::Clone(root);
  std::string rest = path;
  while (!rest.empty()) {
    std::string key;
    if (n.IsSequence()) {
      key = rest.substr(0, rest.find('.'));
      const std::size_t index = key == "x"   ? 0
                                : key == "y" ? 1
                                : key == "z" ? 2
                                             : std::size_t(std::stoul(key));
      n = n[index];
    } else if (n.IsMap()) {
      for (const auto& kv : n) {
        const std::string k = kv.first.as<std::string>();
        if ((rest == k || rest.rfind(k + ".", 0) == 0) && k.size() > key.size()) key = k;
      }
      if (key.empty()) return YAML::Node(YAML::NodeType::Undefined);
      n = n[key];
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    rest = rest.size() > key.size() ? rest.substr(key.size() + 1) : "";
  }
  return n;
}

double parsed(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  return v;
}

// Every column of every example is in the JSON object under its path, with the same number.
TEST(Quantities, EveryColumnIsItsJsonPathWithTheSameValue) {
  for (const char* name :
       {"two_link", "four_bar", "spatial_arm", "slider_crank", "rolling_wheel"}) {
    SCOPED_TRACE(name);
    const Scene scene = loadScene(name);
    QuantitySet q(scene);
    std::vector<double> values;
    const double t =
        scene.model.start_time + 0.37 * (scene.model.end_time - scene.model.start_time);
    q.evaluate(t, values);
    ASSERT_EQ(int(values.size()), q.slotCount());
    std::string json;
    q.appendJson(json, values, true);
    const YAML::Node root = YAML::Load(json);
    EXPECT_EQ(root["scene"].as<std::string>(), scene.name);
    EXPECT_EQ(parsed(root["time"].as<std::string>()), t);
    for (const QuantityColumn& c : q.columns()) {
      const double v = values[std::size_t(c.slot)];
      const YAML::Node n = at(root, c.path);
      if (std::isnan(v)) {
        EXPECT_FALSE(n.IsDefined()) << c.path << " is NaN but present in the JSON";
        continue;
      }
      ASSERT_TRUE(n.IsDefined()) << c.path;
      if (c.boolean) {
        EXPECT_EQ(n.as<bool>(), v != 0.0) << c.path;
      } else {
        EXPECT_EQ(parsed(n.as<std::string>()), v) << c.path;  // exact: shortest round trip
      }
    }
  }
}

// The values are the kinematics' own, computed here without QuantitySet.
TEST(Quantities, ValuesAreTheEvaluatedState) {
  const Scene scene = loadScene("spatial_arm");
  const Model& m = scene.model;
  QuantitySet q(scene);
  std::vector<double> values;
  q.evaluate(1.25, values);
  Data data(m);
  evaluate(m, data, 1.25);
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const std::string base = "coordinates." + m.coordinates[i].name;
    EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".q"))], data.q[i].v);
    EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".qd"))], data.q[i].d);
    EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".qdd"))], data.q[i].dd);
  }
  ASSERT_FALSE(m.points.empty());
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const PointState p = pointState(m, data, int(i));
    const std::string base = "points." + m.points[i].name;
    const char* xyz[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".position." + xyz[k]))], p.I_r_OP[k]);
      EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".velocity." + xyz[k]))], p.I_v_P[k]);
      EXPECT_EQ(values[std::size_t(q.columnIndex(base + ".acceleration." + xyz[k]))], p.I_a_P[k]);
    }
  }
  EXPECT_EQ(values[std::size_t(q.columnIndex("time"))], 1.25);
  EXPECT_EQ(q.columnIndex("points.nope.position.x"), -1);
}

// One line per instant, the same object as the pretty JSON.
TEST(Quantities, JsonLineIsThePrettyObjectOnOneLine) {
  const Scene scene = loadScene("four_bar");
  QuantitySet q(scene);
  std::vector<double> values;
  q.evaluate(0.8, values);
  std::string pretty, line;
  q.appendJson(pretty, values, true);
  q.appendJson(line, values, false);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  const auto squeeze = [](std::string s) {
    std::string out;
    for (char c : s)
      if (c != ' ' && c != '\n') out += c;
    return out;
  };
  EXPECT_EQ(squeeze(pretty), squeeze(line));
  // The pretty layout of `eval --json`: coordinates one per line, frames over several lines.
  EXPECT_EQ(pretty.rfind("{\n  \"scene\": \"four_bar\",\n  \"time\": 0.8,\n", 0), 0u) << pretty;
  EXPECT_NE(pretty.find("\n      \"position\": ["), std::string::npos);
  EXPECT_NE(pretty.find("\"icr\": {\"at_rest\": false, \"at_infinity\": false, \"position\": ["),
            std::string::npos);
}

TEST(Quantities, CsvHeaderNamesEveryColumnAndRowsRoundTrip) {
  const Scene scene = loadScene("two_link");
  QuantitySet q(scene);
  std::string header;
  q.appendCsvHeader(header);
  EXPECT_EQ(header.rfind("time,coordinates.theta1.q,coordinates.theta1.qd,", 0), 0u) << header;
  EXPECT_NE(header.find(",points.Q.velocity.x,"), std::string::npos);
  std::vector<double> values;
  q.evaluate(0.5, values);
  std::string row;
  q.appendCsvRow(row, values);
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = row.find_first_of(",\n", start);
    fields.push_back(row.substr(start, comma - start));
    if (row[comma] == '\n') break;
    start = comma + 1;
  }
  ASSERT_EQ(fields.size(), q.columns().size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const double v = values[std::size_t(q.columns()[i].slot)];
    if (std::isnan(v)) {
      EXPECT_TRUE(fields[i].empty());
    } else {
      EXPECT_EQ(parsed(fields[i]), v) << q.columns()[i].path;
    }
  }
}

TEST(Quantities, UnitsFollowTheQuantity) {
  const Scene scene = loadScene("slider_crank");
  QuantitySet q(scene);
  for (const QuantityColumn& c : q.columns()) {
    const auto has = [&](const char* part) { return c.path.find(part) != std::string::npos; };
    if (has(".velocity.")) {
      EXPECT_EQ(c.unit, "m/s") << c.path;
    }
    if (has(".angular_velocity.")) {
      EXPECT_EQ(c.unit, "rad/s") << c.path;
    }
    if (has(".acceleration.") && !has("angular")) {
      EXPECT_EQ(c.unit, "m/s²") << c.path;
    }
  }
  EXPECT_EQ(q.columns()[0].unit, "s");
}

TEST(Quantities, NumbersAreShortestRoundTrip) {
  EXPECT_EQ(jsonNumber(0.1), "0.1");
  EXPECT_EQ(jsonNumber(-0.0), "0");
  EXPECT_EQ(jsonNumber(NAN), "null");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::strtod(jsonNumber(third).c_str(), nullptr), third);
}

}  // namespace
}  // namespace kinviz
