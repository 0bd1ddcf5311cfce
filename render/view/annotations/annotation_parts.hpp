#pragma once
// Internal to the annotation view (annotation_view.hpp): what every kind of annotation needs
// from the instant shown (places and directions in world units, the picture's basis, sizes in
// pixels as world lengths), and one function per kind (annotation_*.cpp).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/figure/annotation.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/view/motion_samples.hpp"
#include "render/view/palette.hpp"

namespace kinviz::render {

/// Line widths and sizes of annotations, pixels at scale 1.
inline constexpr float kAnnotationLinePx = 1.6f;
inline constexpr float kAnnotationHeadPx = 10.0f;
inline constexpr float kAnnotationLabelPx = 20.0f;
inline constexpr float kGroundLinePx = 2.0f;
inline constexpr float kHatchLinePx = 1.2f;
inline constexpr float kHatchSpacingPx = 9.0f;
inline constexpr float kHatchLengthPx = 9.0f;
/// Most hatches along one line (a line far longer than the picture gets wider spacing).
inline constexpr double kMaxHatches = 2000;

/// The instant and picture an annotation is drawn for.
struct AnnotationContext {
  const kinviz::Scene& scene;
  const Data& data;
  const MotionSamples& motion;
  const Palette& pal;
  Eigen::Vector3d view;   ///< unit, from the scene towards the eye
  Eigen::Vector3d up;     ///< unit, the picture's up in the view plane
  Eigen::Vector3d right;  ///< unit, the picture's right
  double px = 0;          ///< world length of one pixel at scale 1 (scale applied)
  Eigen::Vector3d lift = Eigen::Vector3d::Zero();   ///< towards the eye: over the bodies
  Eigen::Vector3d under = Eigen::Vector3d::Zero();  ///< away from the eye: under the bodies

  /// The world position of a place now.
  Eigen::Vector3d place(const AnnotationPlace& p) const;
  /// The direction now (not normalised; zero when it has none, e.g. a point at rest).
  Eigen::Vector3d direction(const AnnotationDirection& d) const;
  /// The default vertex of an angle from its first direction: the frame's origin, the line's
  /// or the vector's start, the point of a velocity.
  Eigen::Vector3d vertexOf(const AnnotationDirection& d) const;
};

/// A polyline of the annotation colour.
Polyline annotationLine(const std::vector<Eigen::Vector3d>& points, const Color& color,
                        float width_px, bool on_top);
/// Short diagonal hatches along from -> to on the side `side` (unit, perpendicular to the line),
/// as separate polylines appended to `list`.
void addHatches(DrawList& list, const AnnotationContext& c, const Eigen::Vector3d& from,
                const Eigen::Vector3d& to, const Eigen::Vector3d& side);
/// A label in the annotation style, naming `item`.
Text annotationText(const std::string& markup, const Eigen::Vector3d& anchor,
                    const Eigen::Vector2f& offset_px, const AnnotationContext& c, ItemRef item,
                    Align align = Align::Center);
/// The same for text already set in spans.
Text annotationText(std::vector<TextSpan> spans, const Eigen::Vector3d& anchor,
                    const Eigen::Vector2f& offset_px, const AnnotationContext& c, ItemRef item,
                    Align align = Align::Center);

/// The text of a dimension line: its symbol (label markup), its length with units ("0.75 m",
/// two decimals, number and unit upright: quantityText of label_markup.hpp) or
/// "symbol = length".
std::vector<TextSpan> dimensionText(const Annotation& a, double length);

void addAngle(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addJointAngle(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addRightAngle(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addDimension(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addGround(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addPin(DrawList& list, const AnnotationContext& c, const Annotation& a);
void addSliderGuide(DrawList& list, const AnnotationContext& c, const Annotation& a);

/// The arc points of angle `angle` (radians, signed) about the unit `normal` at `centre`,
/// starting on the unit `start` (perpendicular to the normal) at `radius`; more than a full
/// turn draws a spiral (the radius grows by a tenth per turn) so the turns stay apart; at most
/// 4000 segments; no points for an angle or radius that is not finite.
std::vector<Eigen::Vector3d> arcPoints(const Eigen::Vector3d& centre, const Eigen::Vector3d& start,
                                       const Eigen::Vector3d& normal, double angle, double radius);

}  // namespace kinviz::render
