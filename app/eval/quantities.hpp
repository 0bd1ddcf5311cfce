#pragma once
// The quantities `kinviz eval` reports at one instant, as one tree of named values. The JSON
// object of `eval --json` (pretty) and of `eval --times --json` (one line each), the columns
// of `eval --csv` and the series of `kinviz plot` all come from this one walk over the state,
// so a name means the same value everywhere.
//
// A quantity's name is its path in the JSON joined with dots, three-element arrays naming
// their elements x, y, z: "time", "coordinates.theta1.qd", "points.Q.velocity.x",
// "frames.B.rotation.x.y" (row x, column y); other arrays name their elements 0, 1, ...
// ("dynamics.mass_matrix.0.1"). Strings (the scene's and frames' names) are
// constant text, not quantities; booleans are quantities with the values 0 and 1.
//
// The structure is fixed per scene and frame of expression: members that exist only in one
// case (an ICR's "position" when finite, its "direction" at infinity) are kept in the tree
// with conditions on boolean slots; when a condition does not hold they are left out of
// the JSON and their values are NaN (an empty CSV field).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/eval/eval_extras.hpp"
#include "app/eval/eval_terms.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// One scalar quantity: its dotted name, its index in the values and its unit ("m", "m/s",
/// "m/s²", "rad", "rad/s", "rad/s²", "s", "m/rad", or "" for pure numbers).
struct QuantityColumn {
  std::string path;
  int slot = -1;
  std::string unit;
  bool boolean = false;
};

/// A member present only when values[slot] == value.
struct QuantityCondition {
  int slot = -1;
  double value = 0.0;
};

/// A node of the JSON tree.
struct QuantityNode {
  enum class Kind { Object, Array, Number, Bool, String };
  Kind kind = Kind::Object;
  std::string key;  ///< member name in the parent object; empty in an array
  std::vector<QuantityNode> children;
  int slot = -1;          ///< Number, Bool: index into the values
  std::string text;       ///< String: the constant text
  std::string json_key;   ///< the key as JSON with ": " (made once, written per instant)
  std::string json_text;  ///< String: the text as JSON
  bool one_line = false;  ///< Object: printed on one line in the pretty JSON
  std::vector<QuantityCondition> when;  ///< present only when every condition holds
};

/// Every quantity of a scene, evaluated instant by instant.
class QuantitySet {
 public:
  /// in_frame: index of the frame every vector is expressed in; in_given: whether it was asked
  /// for (otherwise each named vector keeps its own frame, as eval does).
  /// jacobian: the point or frame of `eval --jacobian` (eval_extras.hpp), if any.
  /// terms: the "terms" object of `eval --terms` (eval_terms.hpp), when on.
  QuantitySet(const Scene& scene, int in_frame = 0, bool in_given = false,
              JacobianTarget jacobian = {}, TermsRequest terms = {});

  const QuantityNode& root() const { return root_; }
  const std::vector<QuantityColumn>& columns() const { return columns_; }
  /// Number of values one instant fills.
  int slotCount() const { return slot_count_; }
  /// Index into columns() of a dotted name, or -1.
  int columnIndex(std::string_view path) const;
  /// Every dotted name (for did-you-mean suggestions).
  std::vector<std::string> paths() const;

  /// Evaluates the scene at t and writes every value (size slotCount()). Reuses one Data, so
  /// instants in increasing order are evaluated incrementally. Throws what evaluate() throws.
  void evaluate(double t, std::vector<double>& values);

  /// Appends the JSON object of one instant: pretty (the layout of `eval --json`, ending in a
  /// newline) or on one line (JSON Lines, ending in a newline).
  void appendJson(std::string& out, const std::vector<double>& values, bool pretty) const;
  /// Appends the CSV header row (the column paths) and a newline.
  void appendCsvHeader(std::string& out) const;
  /// Appends one CSV row: shortest round-trip numbers, empty for NaN/absent, and a newline.
  void appendCsvRow(std::string& out, const std::vector<double>& values) const;

 private:
  const Scene& scene_;
  int in_;
  bool in_given_;
  Data data_;
  EvalExtras extras_;
  TermsRequest terms_;
  std::optional<DynamicsData> dynamics_;  ///< scratch of the dynamics block, when the scene has one
  QuantityNode root_;
  std::vector<QuantityColumn> columns_;
  int slot_count_ = 0;
};

/// The index of the frame `eval --in NAME` expresses every vector in: 0 (I) without a name.
/// Throws UsageError when NAME is not a frame of the model.
int expressedInFrame(const Model& m, const std::optional<std::string>& name);

/// Shortest text that reads back as the same double ("-0" printed as "0"); "null" when not
/// finite. The number format of every kinviz table.
std::string jsonNumber(double v);
/// Appends jsonNumber(v) to out without a temporary string.
void appendNumber(std::string& out, double v);

}  // namespace kinviz
