format_version: 1
generator: {name: towers, point_spacing_m: 0}
name: towers-override
time_limit_s: 600
vehicles:
  - {name: jurong, role: explorer, position_m: [0, 5, 0.1], yaw_deg: 0}
camera: {hfov_deg: 80}
gimbal: {pitch_limit_deg: 60}
explorer: {mass_kg: 1.5, has_lidar: true}
