format_version: 1
generator: {name: "towers-dense", point_spacing_m: 0.5}
