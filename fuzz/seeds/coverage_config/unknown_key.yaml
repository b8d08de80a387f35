voxel_size_m: 0.5
unknown_key: 1
