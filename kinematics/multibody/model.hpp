#pragma once
// The mechanism model: the fixed structure of a scene (frames in a tree, joint coordinates and
// their motion, points, vectors, loop-closure constraints, mobile bases). It never changes
// while evaluating; the state at one instant lives in Data (evaluate.hpp).
//
// Every scene joint is expanded into a chain of nodes with at most one elementary joint each
// (a rotation about, or a translation along, a fixed axis): a spherical z-x-z joint is three
// revolute nodes, a free joint three prismatic and three revolute nodes. One forward pass over
// the nodes, parents before children, then gives poses, velocities and accelerations exactly.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/keyframes.hpp"
#include "kinematics/quadrotor/quadrotor_spec.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"

namespace kinviz {

/// Where something was written in the scene file (1-based), for errors found while evaluating.
struct SourceLocation {
  int line = 1;
  int column = 1;
  bool command_line = false;  ///< in a --set NAME=VALUE, not in the scene file
};

// ---------------------------------------------------------------------------------------------
// Coordinates and their motion
// ---------------------------------------------------------------------------------------------

/// How a joint coordinate q(t) is given.
enum class MotionKind {
  Constant,    ///< fixed value
  Expression,  ///< closed-form expression of t
  Keyframes,   ///< interpolated keys
  Solved,      ///< unknown of the loop-closure equations
  Linked,      ///< scale * (signal of a mobile base or another coordinate) + offset
  Simulated,   ///< driven by forward dynamics from an initial value and rate (simulation.hpp)
  Flown,       ///< a quadrotor's position or attitude angle (quadrotor_flight.hpp)
};

/// Fixed-step integrators of the equations of motion (simulation.hpp).
enum class Integrator {
  Rk4,                ///< classical fourth-order Runge-Kutta
  SemiImplicitEuler,  ///< qd += h qdd, then q += h qd
};

/// A signal a linked coordinate follows.
struct LinkSource {
  int coordinate = -1;  ///< another coordinate (rolling: x = -r * phi), or
  int base = -1;        ///< a mobile base's state ...
  int signal = -1;      ///< ... entry (MobileBase::Signal)
  double scale = 1.0;
  double offset = 0.0;
};

/// One scalar joint coordinate (an angle in rad or a length) and its motion over time.
struct Coordinate {
  std::string name;
  MotionKind kind = MotionKind::Constant;
  double value = 0.0;  ///< Constant: the value; Solved: the initial guess at the start time
  std::optional<Expression> expression;
  std::optional<Keyframes> keyframes;
  LinkSource link;
  double rate = 0.0;                ///< Simulated: qd at the start time (value: q there)
  std::optional<Expression> force;  ///< Simulated: the applied joint force tau(t), or none
  SourceLocation where;             ///< where its motion (or its joint) is written
  /// Viscous joint damping: the joint force -damping * qd (N m s/rad, N s/m).
  double damping = 0.0;
};

// ---------------------------------------------------------------------------------------------
// Nodes: the kinematic tree
// ---------------------------------------------------------------------------------------------

enum class AxisJoint { Fixed, Revolute, Prismatic };

/// One node: placed on its parent by (R_PN0, P_r_PN0), then moved by its elementary joint,
/// q about / along `axis` (unit, in the node's own frame). Parent index < own index.
struct Node {
  std::string name;
  int parent = -1;  ///< -1: the inertial frame
  Eigen::Matrix3d R_placement = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r_placement = Eigen::Vector3d::Zero();
  AxisJoint joint = AxisJoint::Fixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  int coordinate = -1;
  bool is_frame = true;    ///< false for the hidden intermediate nodes of multi-axis joints
  SpatialInertia inertia;  ///< the mass this node carries, in its own frame (none by default)
};

/// Joint types of the scene format (how a frame moves on its parent).
enum class JointType {
  Fixed,
  Revolute,
  Prismatic,
  Planar,
  Spherical,
  Free,
  Rolling,
  RollingOnCircle,  ///< a wheel rolling on a fixed circle, outside or inside
                    ///< (rolling_on_circle.hpp)
  DiffDrive,
  Bicycle,
  Ackermann,     ///< car-like base with Ackermann steering (ackermann.hpp)
  Intermediate,  ///< not written: an intermediate frame of a spherical or free joint
};

/// The name of a joint type as written in scene files ("diff_drive", ...; "intermediate").
const char* jointTypeName(JointType type);

/// A frame of the scene: a name and the node that carries it. Index 0 is the inertial frame.
struct Frame {
  std::string name;
  std::string label;  ///< label markup for pictures ("I", "B'"), defaults to the name
  int node = -1;      ///< -1 for the inertial frame
  int parent_frame = -1;
  JointType joint_type = JointType::Fixed;
};

/// A point of a frame: fixed to it, or (located_on >= 0) the frame's material point at a place
/// that moves over it: the contact point of a rolling joint, a fixed point of the joint's
/// carrier node. Either way its velocity and acceleration are those of the frame's material
/// point there (a rolling wheel's contact point: zero velocity, acceleration towards the centre).
struct Point {
  std::string name;
  std::string label;
  int frame = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in that frame, or in node located_on
  int located_on = -1;  ///< -1: fixed to the frame; else the node whose fixed point it is at
};

/// A vector between two points, shown as an arrow, with its components in a chosen frame.
struct VectorSpec {
  std::string name;
  std::string label;
  int from = -1;  ///< point index
  int to = -1;    ///< point index
  int expressed_in = 0;
};

/// Loop closure: point a (fixed to frame_a) and point b (fixed to frame_b) coincide, in the
/// components listed (0 = x, 1 = y, 2 = z of the inertial frame).
struct LoopConstraint {
  std::string name;
  int frame_a = 0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  int frame_b = 0;
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::vector<int> components{0, 1};
  SourceLocation where;  ///< the scene's list of loops
};

/// A nonholonomic platform whose planar pose (x, y, theta) and wheel angles are integrated
/// over time from its inputs (4th-order Runge-Kutta on a fixed step grid).
struct MobileBase {
  enum class Kind { DiffDrive, Bicycle, Ackermann };
  /// State entries, also the signals a linked coordinate can follow. WheelC, WheelD, SteerLeft
  /// and SteerRight: Ackermann only (front wheels' spin and steering angles).
  enum Signal {
    X = 0,
    Y = 1,
    Theta = 2,
    WheelA = 3,
    WheelB = 4,
    Steer = 5,
    WheelC = 6,
    WheelD = 7,
    SteerLeft = 8,
    SteerRight = 9,
    SignalCount = 10
  };

  std::string name;
  Kind kind = Kind::DiffDrive;
  /// DiffDrive: left and right wheel speeds (rad/s). Bicycle, Ackermann: rear-axle speed (m/s)
  /// and steering angle (rad; Ackermann: of a virtual wheel at the front axle's centre).
  Expression input_a;
  Expression input_b;
  double wheel_radius = 0.1;
  double track = 0.5;      ///< DiffDrive, Ackermann: distance between the left and right wheels
  double wheelbase = 1.0;  ///< Bicycle, Ackermann: rear to front axle
  Eigen::Vector3d initial = Eigen::Vector3d::Zero();  ///< x, y, theta at the start time
  SourceLocation where;                               ///< its joint in the scene file
  /// Signal names: DiffDrive x y theta left_wheel right_wheel; Bicycle x y theta rear_wheel
  /// front_wheel steer; Ackermann x y theta rear_left_wheel rear_right_wheel front_left_wheel
  /// front_right_wheel steer steer_left steer_right.
  static std::optional<Signal> signalByName(Kind kind, std::string_view name);
};

/// The fixed structure of a scene.
struct Model {
  std::string source;  ///< the scene file's name, for messages
  std::vector<Coordinate> coordinates;
  std::vector<Node> nodes;
  std::vector<Frame> frames;  ///< frames[0] is the inertial frame
  std::vector<Point> points;
  std::vector<VectorSpec> vectors;
  std::vector<LoopConstraint> loops;
  std::vector<MobileBase> bases;
  std::vector<QuadrotorSpec> quadrotors;
  double start_time = 0.0;
  double end_time = 5.0;
  double integration_step = 1e-3;            ///< RK4 step of the mobile bases (s)
  double continuation_step = 1e-2;           ///< time grid of the loop solver's continuation (s)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< I_g, the acceleration of gravity (m/s^2)
  Integrator integrator = Integrator::Rk4;   ///< of the Simulated coordinates
  double simulation_step = 1e-3;             ///< their fixed time step (s)
  /// evaluate() also computes the dynamics into Data::dynamics (the scene shows joint torques
  /// or loop reactions; kinematics/dynamics/dynamics_state.hpp). Needs inertia.
  bool evaluate_dynamics = false;

  /// Index of the frame with this name, or -1.
  int frameIndex(std::string_view name) const;
  /// Index of the point with this name, or -1.
  int pointIndex(std::string_view name) const;
  /// Index of the coordinate with this name, or -1.
  int coordinateIndex(std::string_view name) const;
  /// Number of coordinates that are Solved (unknowns of the loops).
  int solvedCount() const;
  /// Number of loop-closure equations.
  int loopEquationCount() const;
  /// Degrees of freedom: coordinates minus independent loop equations (assumed independent).
  int degreesOfFreedom() const;
  /// True if some node carries mass (the scene has dynamics).
  bool hasInertia() const;
};

}  // namespace kinviz
