preset: reference
layer_stride: 2
astar: {max_expansions: 77}
yield_rule: block_all
