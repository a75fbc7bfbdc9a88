#pragma once
// PipePath: a pipe of one inner diameter D whose centreline is a chain of straight and circular
// bend segments (DESIGN §2). The wall's signed distance is |x - c(s*)| - D/2, c(s*) the nearest
// centreline point; it is exact for the DEM wall contacts and is the geometry the fluid sees.
// Beyond the two open ends the centreline continues straight along the end tangents, so the
// wall (and the distance) is defined for points that have just crossed the inlet or outlet plane.
#include <variant>
#include <vector>

#include "core/vec3.hpp"

namespace ibdem::geometry {

struct StraightSpec {
  double length = 0.0;  // m
};
struct BendSpec {
  double angle_deg = 90.0;     // turning angle, degrees, in (0, 360)
  double radius = 0.0;         // centreline radius of curvature, m (> D/2)
  Vec3 toward{0.0, 0.0, 1.0};  // direction the bend turns toward (its component normal to the
                               // incoming tangent sets the bend plane; must not be parallel to it)
};
using SegmentSpec = std::variant<StraightSpec, BendSpec>;

struct PipeSpec {
  double diameter = 0.0254;       // m
  Vec3 origin{0.0, 0.0, 0.0};     // inlet centre, m
  Vec3 direction{1.0, 0.0, 0.0};  // inlet tangent (flow direction), normalised on construction
  std::vector<SegmentSpec> path;
  /// The paper's elbow: 2.5 D straight, 90 degree bend of radius 1 D up toward +z, 5 D straight.
  static PipeSpec paper_elbow();
};

/// A plane through `point` with unit `normal`.
struct Plane {
  Vec3 point;
  Vec3 normal;
};

struct Aabb {
  Vec3 lo, hi;
};

/// The centreline at arc length s (m), measured from the inlet.
struct CenterlinePoint {
  Vec3 point;
  Vec3 tangent;     // unit, along the flow
  double s = 0.0;   // arc length, m; < 0 before the inlet, > length() past the outlet
  int segment = 0;  // index into the path; -1 before the inlet, n past the outlet
};

/// Result of a wall query for a point x.
struct WallQuery {
  double signed_distance = 0.0;  // |x - c(s*)| - R: negative inside the pipe, m
  Vec3 normal;                   // unit, from the centreline point toward x: the outward wall
                                 // normal (any unit vector normal to the tangent if x is on axis)
  Vec3 wall_point;               // nearest point of the wall, c(s*) + R normal
  CenterlinePoint center;        // the nearest centreline point c(s*)
};

class PipePath {
 public:
  explicit PipePath(const PipeSpec& spec);

  double diameter() const { return diameter_; }
  double radius() const { return 0.5 * diameter_; }
  /// Total centreline length, m.
  double length() const { return length_; }
  int segment_count() const { return static_cast<int>(segments_.size()); }

  /// Centreline point and tangent at arc length s (clamped extrapolation beyond the ends).
  CenterlinePoint centerline(double s) const;
  /// Nearest centreline point, signed distance, wall normal and wall point for x (checks every
  /// segment and the straight extensions beyond both ends).
  WallQuery query(const Vec3& x) const;
  /// The same result as query(x), faster when x is near segment `hint_segment` (pass the
  /// `center.segment` of the previous query of the same grain or cell; any int is accepted). It
  /// tries the hint segment alone, then with its two neighbours, and accepts a nearest point that
  /// is not clamped at the ends of what it tried when x is inside the pipe (|x - c| < R: such a
  /// point is then the global nearest, for a path, end extensions included, that does not come
  /// within D of itself); otherwise it checks the remaining segments (each at most once).
  WallQuery query(const Vec3& x, int hint_segment) const;
  double signed_distance(const Vec3& x) const { return query(x).signed_distance; }

  /// Inlet plane (normal pointing into the pipe, along the flow) and outlet plane (normal along
  /// the flow, pointing out of the pipe).
  Plane inlet() const;
  Plane outlet() const;
  /// Tight bounding box of the pipe's interior (wall surface included), between the inlet and
  /// outlet planes; computed once on construction (exact to ~1e-15 m).
  Aabb bounding_box() const { return box_; }

  /// Local frame at the inlet: tangent t, and two unit vectors e1, e2 spanning the cross-section,
  /// with e2 the component of +z (or of the first bend's `toward` if the inlet is vertical)
  /// normal to t, and e1 = e2 x t. Used for inlet quadrants (paper Fig. 11).
  void inlet_frame(Vec3& t, Vec3& e1, Vec3& e2) const;

  struct Segment {  // internal representation, public for tests and output
    bool is_bend = false;
    double s0 = 0.0, length = 0.0;  // start arc length and length, m
    Vec3 start, t0;                 // start point and start tangent
    // bends only: centre of curvature, radius, unit normal toward the centre at the start (n0),
    // the bend-plane normal b = t0 x n0, and the angle (radians)
    Vec3 center, n0, b;
    double radius = 0.0, angle = 0.0;
    Vec3 end, t1;  // end point and end tangent
  };
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  // One piece of the extended centreline: a segment, or a straight ray beyond an end that is a
  // bend (a straight end segment is itself extended). Precomputed for query().
  struct Piece {
    bool is_bend = false;
    int segment = 0;                // index into segments_ (-1 / n for the rays)
    double s0 = 0.0;                // arc length at `start` (straight) or at angle 0 (bend)
    Vec3 start, t, perp;            // straight: start point, unit direction, a unit normal to t
    double tmin = 0.0, tmax = 0.0;  // straight: allowed range of (x - start).t (may be infinite)
    // bend: centre, in-plane axes ea = -n0 (angle 0) and eb = t0, radius, angle and its cos/sin
    Vec3 center, ea, eb;
    double radius = 0.0, angle = 0.0, cos_angle = 1.0, sin_angle = 0.0;
  };
  struct Candidate;
  void eval_piece(const Piece& p, const Vec3& x, Candidate& c) const;
  WallQuery finish(const Vec3& x, const Candidate& c) const;
  Aabb compute_bounding_box() const;

  double diameter_ = 0.0, length_ = 0.0;
  std::vector<Segment> segments_;
  std::vector<Piece> pieces_;
  int piece_offset_ = 0;  // piece index of segment 0 (1 when a ray precedes a leading bend)
  Aabb box_;
};

}  // namespace ibdem::geometry
