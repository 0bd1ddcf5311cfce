// Dimension lines: extension lines from the two places, a line between them offset to one side
// with arrowheads at both ends, and the value (with units) or a symbol beside it.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "render/text/label_markup.hpp"
#include "render/view/annotations/annotation_parts.hpp"

namespace kinviz::render {

namespace {

constexpr float kOffsetPx = 30.0f;
constexpr float kGapPx = 4.0f;
constexpr float kOvershootPx = 6.0f;
constexpr float kTextGapPx = 13.0f;

// Appends `more` to `spans`, a span of the same style as the last one joining it.
void append(std::vector<TextSpan>& spans, const std::vector<TextSpan>& more) {
  for (const TextSpan& s : more) {
    if (!spans.empty()) {
      TextSpan& last = spans.back();
      if (last.script == s.script && last.bold == s.bold && last.italic == s.italic &&
          last.serif == s.serif) {
        last.text += s.text;
        continue;
      }
    }
    spans.push_back(s);
  }
}

}  // namespace

/// The text of a dimension: the symbol, the value with its units, or "symbol = value".
std::vector<TextSpan> dimensionText(const Annotation& a, double length) {
  std::vector<TextSpan> out;
  const bool symbol = a.has_label && !a.label.empty();
  if (symbol) out = parseLabel(a.label);
  if (!a.value) return out;
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << length;
  if (symbol) append(out, parseLabel(" = "));
  append(out, quantityText(os.str(), a.units));
  return out;
}

void addDimension(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Eigen::Vector3d P = c.place(a.from), Q = c.place(a.to);
  const Eigen::Vector3d d = Q - P;
  const double length = d.norm();
  if (!(length > 1e-12)) return;
  Eigen::Vector3d n = c.view.cross(d / length);  // left of P -> Q on the picture
  if (n.norm() < 1e-6) return;                   // along the line of sight: no extent to show
  n.normalize();
  const double offset = a.size != 0.0 ? a.size : kOffsetPx * c.px;
  const double sign = offset > 0 ? 1.0 : -1.0;
  const Eigen::Vector3d P1 = P + offset * n + c.lift, Q1 = Q + offset * n + c.lift;
  for (const Eigen::Vector3d& end : {P, Q}) {
    list.polylines.push_back(
        annotationLine({end + c.lift + sign * kGapPx * c.px * n,
                        end + c.lift + (offset + sign * kOvershootPx * c.px) * n},
                       c.pal.text, 1.0f, true));
  }
  const Eigen::Vector3d M = 0.5 * (P1 + Q1);
  const std::size_t first = list.arrows.size();
  for (const Eigen::Vector3d& end : {P1, Q1}) {
    Arrow half;
    half.tail = M.cast<float>();
    half.head = end.cast<float>();
    half.color = c.pal.text;
    half.quantity = Quantity::Other;
    half.width_px = 1.2f;
    half.head_px = kAnnotationHeadPx;
    list.arrows.push_back(half);
  }
  std::vector<TextSpan> text = dimensionText(a, length);
  if (!text.empty())
    list.texts.push_back(annotationText(std::move(text), M + sign * kTextGapPx * c.px * n,
                                        Eigen::Vector2f(0, 7), c, {ItemKind::Arrow, int(first)}));
}

}  // namespace kinviz::render
