# The buoy on three legs of examples/system_buoy_three_legs.toml as a MoorPy YAML file:
# chain from each anchor (100 m of water, 400 m from the buoy's axis, headings 0, 120 and
# 240 deg) to a subsea float (500 kg, 2.5 m^3: free points, found by the statics), rope
# from the float to a fairlead on the buoy (5 m from its axis, 2 m down). MoorPy's YAML has
# no bodies: the buoy is the vessel, held at the origin.
# Run: cablebody statics examples/system_buoy_three_legs.yaml
water_depth: 100.0
rho: 1025.0

line_types:
  - {name: chain, diameter: 0.076, mass_density: 110.0, stiffness: 6.0e+8}
  - {name: rope, diameter: 0.12, mass_density: 14.0, stiffness: 1.2e+8}

points:
  - {name: fairlead1, type: vessel, location: [5.0, 0.0, -2.0]}
  - {name: float1, type: free, location: [210.0, 0.0, -70.0], mass: 500.0, volume: 2.5}
  - {name: anchor1, type: fixed, location: [400.0, 0.0, -100.0]}
  - {name: fairlead2, type: vessel, location: [-2.5, 4.330127, -2.0]}
  - {name: float2, type: free, location: [-105.0, 181.865335, -70.0], mass: 500.0, volume: 2.5}
  - {name: anchor2, type: fixed, location: [-200.0, 346.410162, -100.0]}
  - {name: fairlead3, type: vessel, location: [-2.5, -4.330127, -2.0]}
  - {name: float3, type: free, location: [-105.0, -181.865335, -70.0], mass: 500.0, volume: 2.5}
  - {name: anchor3, type: fixed, location: [-200.0, -346.410162, -100.0]}

lines:
  - {name: chain1, endA: anchor1, endB: float1, type: chain, length: 200.0}
  - {name: rope1, endA: float1, endB: fairlead1, type: rope, length: 220.0}
  - {name: chain2, endA: anchor2, endB: float2, type: chain, length: 200.0}
  - {name: rope2, endA: float2, endB: fairlead2, type: rope, length: 220.0}
  - {name: chain3, endA: anchor3, endB: float3, type: chain, length: 200.0}
  - {name: rope3, endA: float3, endB: fairlead3, type: rope, length: 220.0}
