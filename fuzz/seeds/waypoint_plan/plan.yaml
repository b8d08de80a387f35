cruise_speed_mps: 3
vehicles:
  jurong:
    - {position_m: [0, 5, 10], yaw_deg: 90, gimbal_pitch_deg: 10, hold_s: 2}
    - {position_m: [10, 5, 10]}
  changi: []
