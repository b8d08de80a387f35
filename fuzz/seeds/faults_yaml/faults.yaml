format_version: 1
faults:
  - {kind: kill, vehicle: changi, time_s: 225}
  - {kind: cut_links, vehicle: changi, from_s: 20, to_s: 220}
  - {kind: cut_links, vehicle: changi, other: jurong, from_s: 20, to_s: 220}
  - {kind: stop_lidar, vehicle: jurong, from_s: 100}
