# NBVP baseline (--method nbvp): Bircher et al., "Receding Horizon
# 'Next-Best-View' Planner for 3D Exploration", ICRA 2016, on a ground
# vehicle (RRT nodes on walkable ground). These are the defaults written out.
# [nbvp]: the authors' released configuration (github.com/ethz-asl/nbvplanner,
# interface_nbvp_rotors/resource/exploration.yaml); [ours]: our choice, why in
# planners/nbvp/include/oto/planners/nbvp/nbvp.hpp. Map, traversability and the sensor
# (vertical FoV, height, min range) are shared with the TARE planner and the
# run, as for every method.
planner:
  nbvp:
    gain_range_m: 7.5            # [ours] TARE's indoor coverage range for the same VLP-16 (the authors: 1.5 m for a 5 m camera)
    max_edge_m: 1.0              # [nbvp] tree/extension_range
    degressive_coeff_per_m: 0.5  # [nbvp] gain/degressive_coeff (lambda)
    initial_nodes: 30            # [nbvp] tree/initial_iterations
    cutoff_nodes: 200            # [nbvp] tree/cuttoff_iterations
    max_failures_per_node: 100   # [ours] the authors allow 1000 failed extensions
    zero_gain_m3: 1.0            # [ours] the authors: 0 on the branch value; here on a node's own gain
    done_after_cycles: 3         # [ours] the authors stop at the first cycle without gain
    execute_length_m: 3.0        # [ours] one planning period at 2 m/s plus the braking distance
    # sample_half_extent_m: unset = [nbvp] samples over the whole explored box (a number limits it around the robot)
