transit_speed_mps: 3.5
clearance_voxels: 2
early_plan_time_share: 0.15
astar_max_expansions: 20000
