#pragma once
// What a measurement is, on a registered topology (paper §3.1, plus heights as ISO 7250 and
// ANSUR II take them). Vertex and part indices are resolved from landmark and part names when a
// training set is loaded, so the engine works on plain indices.

#include <Eigen/Core>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mensura {

enum class MeasurementKind { Euclidean, Geodesic, Circumference, Composite, Height, Mass };
enum class MeasurementGroup { Heights, Lengths, Circumferences, Breadths, Mass };

// Straight-line distance between two vertices.
struct EuclideanDefinition {
  int from = 0;
  int to = 0;
};

// Shortest path between two vertices on the edge graph (Dijkstra).
struct GeodesicDefinition {
  int from = 0;
  int to = 0;
};

// Perimeter of the 2D convex hull of the plane slice of a body part, taking the chain that
// contains `point` (or the one nearest it).
struct CircumferenceDefinition {
  int point = 0;                            // the plane passes through this vertex
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY(); // plane normal, used when normalAxis is unset
  std::optional<std::array<int, 2>> normalAxis;      // else normal = V[b] - V[a] on the measured mesh
  int part = -1;                            // index into MeasurementSet::parts; -1 = whole mesh
};

// A sum of geodesics, as the paper's knee and arm circumferences (4 geodesics each).
struct CompositeDefinition {
  std::vector<GeodesicDefinition> paths;
};

// Vertical distance along the up axis: from `top` to the floor (the lowest vertex) when
// bottom is -1, else from top to bottom.
struct HeightDefinition {
  int top = 0;
  int bottom = -1;
};

// Body mass (kg): the volume the whole mesh encloses (core/measure/EnclosedVolume.h) times a
// uniform density. Needs a closed mesh; the one measurement whose value is not in mm.
struct MassDefinition {
  double density = 1000.0; // kg / m^3

  double kilogramsPerCubicMillimetre() const { return density * 1e-9; }
};

using MeasurementShape = std::variant<EuclideanDefinition, GeodesicDefinition,
                                      CircumferenceDefinition, CompositeDefinition,
                                      HeightDefinition, MassDefinition>;

struct MeasurementDefinition {
  std::string name;        // stable identifier, ISO 7250 / ANSUR II style: "chest_circumference"
  std::string label;       // for people: "Chest circumference"
  MeasurementGroup group = MeasurementGroup::Lengths;
  std::string ansurColumn; // ANSUR II CSV column with the same meaning, or empty
  MeasurementShape shape;

  MeasurementKind kind() const { return static_cast<MeasurementKind>(shape.index()); }
  bool isMass() const { return kind() == MeasurementKind::Mass; }
};

// A value as the length it stands for, in mm, so that misfits of lengths and masses add up:
// a length is itself; a mass is the side of the cube of its volume, so that 1 % more mass counts
// as a third of 1 % of that side (about 1.4 mm for 70 kg), as it does when a body grows evenly.
double lengthEquivalent(const MeasurementDefinition& measurement, double value);

// The error beyond which a body misses its target: 10 mm for a girth (circumference or
// composite), 1 % for a weight, 1 mm for any other length. The real-people goals' "broken".
double missLimit(const MeasurementDefinition& measurement, double target);

struct BodyPart {
  std::string name;
  std::vector<int> faces; // triangle indices of the part, sorted, unique
};

// Everything needed to measure bodies of one topology.
struct MeasurementSet {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();    // unit; heights are taken along it
  Eigen::Vector3d front = Eigen::Vector3d::UnitZ(); // unit; the direction the body faces
  std::map<std::string, int> landmarks;             // name -> vertex index
  std::vector<BodyPart> parts;
  std::vector<MeasurementDefinition> measurements;

  // Index of the measurement with that name, or -1.
  int indexOf(const std::string& name) const;
  // Index of the other side's measurement ("x_left" for "x_right" and back), or -1.
  int otherSideOf(int index) const;
};

const char* toString(MeasurementKind kind);
const char* toString(MeasurementGroup group);
std::optional<MeasurementKind> measurementKindFromString(const std::string& text);
std::optional<MeasurementGroup> measurementGroupFromString(const std::string& text);

} // namespace mensura
