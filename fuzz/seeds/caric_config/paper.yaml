preset: paper
map:
  voxel_size_m: 2.5
  global_min_W_m: [-200, -200, -100]
  global_max_W_m: [200, 200, 100]
  drone_filter_shape: sphere
  submap_padding_voxels: 2
path_start: first_explorer
layer_metric: unit_face4
entry_origin: min_corner
roster_complete_when_all_reported: false
