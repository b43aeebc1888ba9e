# TARE's planner parameters for multi-level scenes (garage): TARE's
# published garage settings (DESIGN.md §4). These equal the built-in defaults
# for worlds with multi_level: true; pass with --config to change them.
planner:
  map:
    resolution_m: 0.3            # TARE's rolling occupancy grid
  viewpoints:
    horizon_size_m: 48.0         # 40 x 40 viewpoints ...
    min_clearance_m: 0.6         # viewpoints keep 0.3 m beyond the body from obstacles
    lattice_resolution_m: 1.2    # ... at 1.2 m
  coverage:
    coverage_range_m: 12.0
  selection:
    tries: 10                    # randomized greedy set covers per cycle
    min_gain: 15.0
  subspaces:
    cell_size_m: 9.6             # horizon / 5
    cell_height_m: 3.5           # one layer per deck
  frontier_window_m: 96.0        # full frontier detection window (2 x horizon)
  traversability:
    safety_margin_m: 0.15        # hard clearance beyond the 0.3 m footprint
    comfort_margin_m: 0.45       # closer than this costs extra
    proximity_cost: 2.0
