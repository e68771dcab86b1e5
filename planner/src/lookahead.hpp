// MSLTP, the paper's Algorithm 1 (sections 2.4 and 2.5): reverse and forward velocity planning over
// a window of k segments, in the squared transition speeds w_j = v_t,j^2 at the corners.
//
// Why squared speeds. A corner's transition radius is L_s,j = c_j w_j (eq. 10 corrected, see
// transition.hpp). The straight part of segment j is what its two transitions leave of it,
//   L_c,j = L_j - c_{j-1} w_{j-1} - c_j w_j,
// and it must take the speed from w_{j-1} to w_j at A_j = A_max,j (eq. 14-16):
//   (accelerate)  w_j - w_{j-1} <= 2 A_j L_c,j
//   (decelerate)  w_{j-1} - w_j <= 2 A_j L_c,j
// Both are linear in (w_{j-1}, w_j), and so are the caps 0 <= w_j <= W_j (feeds, V_max of both
// segments, L_s <= min(L_j, L_{j+1}) / 2, corner tolerance). Adding the two gives L_c,j >= 0.
//
// Reverse pass (2.4). U_j is the largest w_j from which the rest of the window can still be brought
// to rest at its end; the set of such w_j is the interval [0, U_j] (a projection of a convex set
// that contains w = 0). U_{k} = 0, and U_{j-1} follows from U_j in closed form (reverse_bound
// below). The paper's revision of a transition (eq. 11-13: radius (1-a) L_s, speed v_t sqrt(1-a))
// is the relation L_s = c v_t^2 at a lower v_t, which this formulation keeps by construction.
//
// Forward pass (2.5). From the committed start w_0 (w_0 <= U_0), the end corner of the first
// segment takes the largest w_1 in [0, U_1] that its straight part can reach (forward_bound).
//
// Correction of the paper. Its reverse pass takes each corner as fast as its segment allows, then
// revises. At corners sharper than 90 degrees, 1 - 2 A_j c_{j-1} < 0: a faster blend at the start
// of a segment uses more of its length (L_s grows with w) than it saves in braking distance, so the
// greedy reverse pass overestimates what the start can be, and a sliding window can then start
// faster than its first segment allows. The exact bound here handles both signs.
//
// Sliding-window safety (MRTSLTP). The next window contains this one's remaining segments plus one;
// U is monotone in the bound at the window's end, so a w_1 <= U_1 committed now is <= U_1 of every
// later window: the planner never needs more than the next k segments to be known.
#pragma once

namespace mrtsltp::planner {

// The scalars the two passes need of one segment of the window.
struct WindowSegment {
  double length = 0;                   // L_j
  double accel = 0;                    // A_max,j (eq. 3)
  double end_radius_per_speed_sq = 0;  // c of the corner at the segment's end (0 at the window end)
  double end_speed_sq_cap = 0;         // W_j: cap on w at that corner (0 at the window end)
};

// Reverse step of 2.4: the largest w at the start corner of `segment` (whose own coefficient is
// `start_c`, cap `start_cap`) such that some w' in [0, end_bound] at its end corner is reachable.
double reverse_bound(const WindowSegment& segment, double start_c, double start_cap,
                     double end_bound);

// Forward step of 2.5: the largest w in [0, end_bound] at the end corner of `segment` reachable
// from `start_speed_sq`, when the transition at its start already uses `start_radius` of it.
// When even full braking cannot get below end_bound (after a feed override decrease or a stop
// command lowered the caps, 3.1-3.2), the lowest reachable w: brake as hard as the limits allow.
// That w stays within the bounds of the limits alone, because the start was reached by a plan
// that respected them (the stoppable set of the limits is an interval containing 0).
double forward_bound(const WindowSegment& segment, double start_speed_sq, double start_radius,
                     double end_bound);

// Reverse pass over a window: bounds[j] = U_j, the bound at the end corner of segments[j],
// j = 0..count-1 (bounds[count-1] = 0).
void reverse_pass(const WindowSegment* segments, int count, double* bounds);

// Algorithm 1 on a whole window: reverse pass, then forward planning segment by segment from the
// committed start (w_0, start radius). corner_speed_sq[j] = w at the end corner of segments[j].
// The streaming planner executes only the first of them; the others are the plan it would follow
// if no more positions arrived.
void plan_window(const WindowSegment* segments, int count, double start_speed_sq,
                 double start_radius, double* corner_speed_sq);

}  // namespace mrtsltp::planner
