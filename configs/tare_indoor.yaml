# TARE's planner parameters for single-level scenes (maze, indoor): TARE's
# published indoor settings (DESIGN.md §4). These equal the built-in defaults
# for worlds with multi_level: false; pass with --config to change them.
planner:
  map:
    resolution_m: 0.3            # TARE's rolling occupancy grid
  viewpoints:
    horizon_size_m: 30.0         # 50 x 50 viewpoints ...
    min_clearance_m: 0.6         # viewpoints keep 0.3 m beyond the body from obstacles
    lattice_resolution_m: 0.6    # ... at 0.6 m
  coverage:
    coverage_range_m: 7.5
  selection:
    tries: 10                    # randomized greedy set covers per cycle
    min_gain: 15.0
  subspaces:
    cell_size_m: 6.0             # horizon / 5
    cell_height_m: 20.0          # one layer
  frontier_window_m: 60.0        # full frontier detection window (2 x horizon)
  traversability:
    safety_margin_m: 0.15        # hard clearance beyond the 0.3 m footprint
    comfort_margin_m: 0.45       # closer than this costs extra
    proximity_cost: 2.0
