// Every byte of `eval --json` is valid UTF-8 (docs/eval-json.md): a name's bytes that are not
// UTF-8 are written \uFFFD. A scene file cannot hold such bytes any more (the reader refuses
// them, tests/bad_inputs/invalid_utf8_name), so the names are set on a loaded scene here.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "app/eval/quantities.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/multibody/utf8_text.hpp"

namespace kinviz {
namespace {

TEST(QuantitiesUtf8, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  Scene scene = loadScene("two_link");
  scene.name = "two\xff_link";
  // A stray continuation byte, a cut-short sequence, an overlong '/', a surrogate; then
  // valid UTF-8 (e acute, the degree sign) and a control character.
  scene.model.frames[1].name = "F\x80\xe2\x82-\xc0\xaf\xed\xa0\x80|\xc3\xa9\xc2\xb0\x01";
  QuantitySet q(scene);
  std::vector<double> values;
  q.evaluate(0.5, values);
  std::string json;
  q.appendJson(json, values, true);
  EXPECT_EQ(firstInvalidUtf8(json), json.size());
  EXPECT_NE(json.find("\"two\\uFFFD_link\""), std::string::npos);
  const std::string key =
      "\"F\\uFFFD\\uFFFD\\uFFFD-\\uFFFD\\uFFFD\\uFFFD\\uFFFD\\uFFFD|\xc3\xa9\xc2\xb0\\u0001\"";
  EXPECT_NE(json.find(key), std::string::npos) << json.substr(0, 2000);
  const YAML::Node root = YAML::Load(json);  // still one JSON object
  EXPECT_TRUE(root["frames"].IsMap());
}

}  // namespace
}  // namespace kinviz
