gimbal: surface
surface_range_m: 6
clearance_voxels: 3
cruise_speed_mps: 2
