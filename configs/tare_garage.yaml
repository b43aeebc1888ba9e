# TARE's planner parameters for multi-level scenes (garage): TARE's
# published garage settings (DESIGN.md §4). The profile of every world with
# multi_level: true (unless the world's planner_profile or --profile names
# another); the header defaults hold the rest.
planner:
  # frontier_window_m and subspaces.cell_size_m follow the horizon (2 x and
  # 1/5 of it, as in TARE) unless set.
  map:
    resolution_m: 0.3            # TARE's rolling occupancy grid
  viewpoints:
    horizon_size_m: 48.0         # 40 x 40 viewpoints ...
    min_clearance_m: 0.6         # viewpoints keep 0.3 m beyond the body from obstacles
    lattice_resolution_m: 1.2    # ... at 1.2 m
    horizon_roll_fraction: 0.0   # ours: centred on the robot each cycle; TARE's release: 0.2 (rolls 40 / 5 = 8 cells at a time)
  coverage:
    coverage_range_m: 12.0
  selection:
    tries: 10                    # randomized greedy set covers per cycle
    min_gain: 15.0
    reuse_last_selected: false   # ours; TARE's release: true (keeps last cycle's viewpoints that still see min_gain)
  subspaces:
    cell_height_m: 3.5           # one layer per deck
  traversability:
    safety_margin_m: 0.15        # hard clearance beyond the 0.3 m footprint
    comfort_margin_m: 0.45       # closer than this costs extra
    proximity_cost: 2.0
