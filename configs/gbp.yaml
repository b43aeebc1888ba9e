# GBP baseline (--method gbp): Dang et al., "Graph-based path planning for
# autonomous robotic exploration in subterranean environments", IROS 2019,
# on a ground vehicle. These are the defaults written out. [gbp]: the
# authors' released ground-robot settings (github.com/ntnu-arl/gbplanner_ros,
# gbplanner/config/smb/gbplanner_config.yaml); [ours]: our choice, why in
# planners/gbp/include/oto/planners/gbp/gbp.hpp. Map, traversability and the sensor are
# shared with the TARE planner and the run, as for every method.
planner:
  gbp:
    gain_range_m: 7.5               # [ours] the authors count to 20 m on 0.8 m voxels; shortened for speed
    local_half_extent_xy_m: 15.0    # [gbp] BoundedSpaceParams/Local (30 x 30 m)
    local_half_extent_z_m: 3.0      # [gbp] BoundedSpaceParams/Local
    max_edge_m: 3.0                 # [gbp] edge_length_max
    neighbour_radius_m: 2.5         # [gbp] nearest_range
    max_vertices: 500               # [gbp] num_vertices_max
    max_samples: 2000               # [gbp] num_loops_cutoff
    length_penalty_per_m: 0.07      # [gbp] path_length_penalty (gamma_D)
    direction_penalty_per_m: 0.3    # [gbp] path_direction_penalty (gamma_S)
    execute_length_m: 6.0           # [gbp] traverse_length_max
    frontier_unknown_fraction: 0.05 # [gbp] frontier_percentage_threshold
    zero_gain_m3: 1.0               # [ours] as NBVP's
    frontier_spacing_m: 3.0         # [ours] global frontier vertices kept apart
    max_new_frontiers: 5            # [ours] per local plan
    trajectory_spacing_m: 1.5       # [ours] TARE's keypose spacing
    replan_remaining_m: 2.0         # [ours] replan before the current path ends
    give_up_views: 3                # [ours] unmappable unknown cells stop counting (TARE's give-up)
