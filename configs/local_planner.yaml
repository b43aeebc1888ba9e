# Navigation as on the paper's robot (issue 28, not yet the default): CMU's
# terrain analysis, local planner and path follower drive the robot; TARE and
# OTO hand over TARE's released lookahead waypoint, GBP and NBVP their
# paths as their releases execute them (GBP the whole path, planning again
# once it is driven; NBVP the best branch's first edge). The planner's
# traversability then lets doors the body fits through with 6 cm each side
# (0.72 m) pass wherever its 0.3 m grid falls, also when the floor beyond
# them is unseen, and closes places where navigation reports refused motion
# or gives a way up; the local planner keeps 0.36 m from obstacles at every
# path scale; the robot drives through narrow doors on their axis
# and takes wide blocks' tops for obstacles. Layer it with --config
# after the profile:
#   oto_explore --world worlds/indoor.yaml --method tare --config configs/local_planner.yaml
navigation:
  mode: local_planner            # ours: follower (default) | local_planner (CMU's stack)
  terrain:
    max_step_m: 0.15             # ours (CMU: none): ground only where reached in steps of 0.15 m; higher edges are walls or drops
  local_planner:
    min_clearance_m: 0.36        # ours (CMU: none): its 0.45 m x 0.75 scale threads 0.675 m gaps; the body's 0.3 m + the planner's 6 cm margin
  gap_approach:
    approach_m: 1.0              # ours (CMU: none): doors narrower than 1.125 m are driven through on their axis
    min_width_m: 0.72            # ours: ... if at least the doors the planner opens (0.6 m body + 2 x 0.06 m)
planner:
  refusal_memory_s: 120          # ours: cells where motion was refused are closed this long
  lookahead:
    motion_goal: lookahead       # TARE release: GetLookAheadPoint / PublishWaypoint
    use_momentum: true           # TARE release: kUseMomentum (indoor and garage configs); the header's default
    momentum_leg_m: 4.0          # ours: momentum also from turns counted over 4 m motions (a shuttle along legs under 24 m)
    momentum_keeps_global: true  # ours: with momentum on, a committed global route beats a local tour that leads back
    accept_entry_on_arrival: true  # ours: arriving at the goal of the loop's entry, driven there the way back, settles it
  viewpoints:
    horizon_roll_fraction: 0.2   # TARE release: the viewpoint grid rolls by kRolloverStepsize = kNumber / 5
  selection:
    reuse_last_selected: true    # TARE release: SolveLocalCoverageProblem's reused_viewpoint_indices
  gbp:
    replan_remaining_m: 0.0      # [gbp] pci_general, planner_trigger_lead_time 0: the next plan once the path is done
  nbvp:
    execute_length_m: 1.0        # [nbvp] exploration.cpp: only the best branch's first edge is sent
  map:
    extent_step_back_returns: 9  # ours: obstacle extents that do not grow with range noise (doors stay open)
  traversability:
    safety_margin_m: 0.06        # ours: the 0.72 m gaps navigation threads; a 0.75 m door holds the 0.6 m body with 7.5 cm each side
    subcell_search_m: 0.15       # ours: clearance searched within the cell (half a 0.3 m cell)
    support_under_obstacles: true  # ours: a door's jambs stand in its cells' neighbours
    unseen_supports: true        # ours: unseen floor beyond a door supports its cells
