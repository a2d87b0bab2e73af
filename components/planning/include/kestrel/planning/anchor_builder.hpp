// Static-obstacle anchors without an ESDF (paper §IV-B after EGO-Planner): the control polygon is
// walked (every half voxel) between the fixed start and end control points; every stretch that
// crosses inflated voxels is bracketed by the free control points before and after it, a grid A*
// path is found between those two, and for each control point Q_j inside the stretch the path
// point on the plane through Q_j normal to the polygon tangent (Q_{j+1} - Q_{j-1}) gives the
// escape direction d = (path point - Q_j) / |.|. Walking from Q_j along d to the first free
// point gives the obstacle surface s; the anchor is p = s + clearance d with v = -d (into the
// obstacle), so g((Q_j - p) · v) penalises Q_j until it is `clearance` beyond the surface.
#pragma once

#include <vector>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/cost_terms.hpp"
#include "kestrel/planning/grid_astar.hpp"

namespace kestrel::planning {

struct AnchorConfig {
  double clearance_m = 0.1;       // how far beyond the inflated surface the anchor plane lies
  double search_margin_m = 1.5;   // grid A* box around the stretch's ends
  int max_expansions = 20000;     // grid A* budget per stretch
  int max_anchors_per_point = 4;
  bool unknown_is_occupied = false;
};

struct AnchorBuildResult {
  int colliding_stretches = 0;  // found on the control polygon
  int unresolved = 0;           // stretches for which no A* path was found
  int added = 0;                // anchors added
};

// Appends anchors for control points fixed_start..N-1-fixed_end (the free ones) to *anchors.
// A control point that already has an anchor plane it has not yet crossed gets no new one.
AnchorBuildResult build_static_anchors(const ControlPoints& q, int fixed_start, int fixed_end,
                                       const mapping::LocalGrid& grid, const AnchorConfig& config,
                                       GridAstar* astar, std::vector<Anchor>* anchors);

}  // namespace kestrel::planning
