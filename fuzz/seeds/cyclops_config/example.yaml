grid_m: 5
unseen_blocks: true
silent_rays_free: false
silent_ray_azimuth_stride: 3
escape_voxel_m: 1.0
stuck_yield_s: 2.5
