#pragma once
// Annotations of a figure, as built from the scene file's `annotations:` list
// (docs/scene-format.md, "Annotations"): the textbook drawing vocabulary. Angle arcs between two
// directions or for a joint coordinate, right-angle marks, free text, a title and a caption,
// dimension lines, label-only points, ground hatching, pin supports and slider guides. Names
// are resolved to indices and numbers compiled; the geometry of each instant is computed by the
// scene view (render/view/annotations/annotation_view.hpp) from the evaluated Data.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "kinematics/multibody/model.hpp"

namespace kinviz {

enum class AnnotationType {
  Angle,        ///< an arc between two directions at a point
  JointAngle,   ///< an arc spanning a revolute coordinate, from the parent's axis to the child's
  RightAngle,   ///< a small square corner between two directions
  Text,         ///< free text at a place or at an image position
  Title,        ///< the figure's title, centred at the top
  Caption,      ///< the figure's caption, centred at the bottom
  Dimension,    ///< a dimension line between two places with a value or a symbol
  PointLabel,   ///< a point shown only by its label
  Ground,       ///< a ground line with short diagonal hatches
  Pin,          ///< a fixed pivot: a pin on a triangle on hatched ground
  SliderGuide,  ///< two parallel lines along a prismatic joint's axis
};

/// The name of an annotation type as written in scene files ("right_angle", ...).
const char* annotationTypeName(AnnotationType type);

/// Where an annotation is: a point (moves with it), a frame's origin, or fixed in I.
struct AnnotationPlace {
  enum class Kind { Fixed, Point, Frame };
  Kind kind = Kind::Fixed;
  int index = -1;                                      ///< point or frame index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Fixed: in I
};

/// A direction at an instant: a frame's axis, the line from one point to another, a declared
/// vector, or a point's velocity or acceleration.
struct AnnotationDirection {
  enum class Kind { FrameAxis, Line, Vector, Velocity, Acceleration };
  Kind kind = Kind::FrameAxis;
  int frame = 0;           ///< FrameAxis
  int axis = 0;            ///< FrameAxis: 0 x, 1 y, 2 z
  double sign = 1.0;       ///< FrameAxis: -1 for "-F.x"
  int from = -1, to = -1;  ///< Line: point indices
  int vector = -1;         ///< Vector: index into Model::vectors
  int point = -1;          ///< Velocity, Acceleration
};

/// Image corners and edges of free text (`image: top_left`, ...).
enum class ImageCorner { None, TopLeft, TopRight, BottomLeft, BottomRight };

/// Which way a pin support's ground lies from the pin, on the picture.
enum class Towards { Down, Up, Left, Right };

/// One annotation; which fields are used depends on the type (docs/scene-format.md).
struct Annotation {
  AnnotationType type = AnnotationType::Text;
  std::string label;  ///< markup: the angle's label, the dimension's symbol, the text
  bool has_label = false;
  AnnotationPlace at;        ///< Angle, RightAngle: the vertex; Text, Pin: the place
  bool has_at = false;       ///< Angle, RightAngle: given (else from the first direction)
  AnnotationPlace from, to;  ///< Dimension, Ground: the two ends
  AnnotationDirection from_dir, to_dir;  ///< Angle, RightAngle
  int coordinate = -1;                   ///< JointAngle
  int node = -1;                         ///< JointAngle, SliderGuide: the node of the coordinate
  int frame = -1;                        ///< SliderGuide: the frame
  int point = -1;                        ///< PointLabel
  /// World units; 0: automatic (a size in pixels). Angle: radius; RightAngle: side; Dimension:
  /// signed offset (positive: left of from -> to on the picture); Pin: height; SliderGuide:
  /// the distance between the lines.
  double size = 0.0;
  bool arrow = false;               ///< Angle: an arrowhead at the `to` end (JointAngle: always)
  bool reference = false;           ///< Angle, JointAngle: the `from` side drawn as a dashed line
  bool value = false;               ///< Dimension: show the computed length
  std::string units = "m";          ///< Dimension: after the value
  bool hatch_left = false;          ///< Ground: hatches on the left of from -> to (default right)
  bool hatched = false;             ///< SliderGuide: hatches outside both lines
  Towards towards = Towards::Down;  ///< Pin
  ImageCorner corner = ImageCorner::None;               ///< Text at a corner of the image, or
  std::optional<Eigen::Vector2d> image;                 ///< Text at fractions of width and height
  Eigen::Vector2d offset_px = Eigen::Vector2d::Zero();  ///< Text: moved by pixels (x right, y down)
  SourceLocation where;                                 ///< the annotation in the scene file
};

}  // namespace kinviz
