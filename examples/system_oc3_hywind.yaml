# The OC3 Hywind spar's mooring (Jonkman, "Definition of the Floating System for Phase IV
# of OC3", NREL/TP-500-47535, 2010) as a MoorPy YAML file (MoorPy's System(file=...)
# layout): three lines of 902.2 m from fairleads 5.2 m from the spar's axis and 70 m below
# the still water line to anchors 853.87 m away on a seabed 320 m down, headings 0, 120 and
# 240 deg. The fairleads are on the vessel, held at the origin: the statics gives the
# fairlead tensions and the mooring stiffness at the spar's reference point.
# Run: cablebody statics examples/system_oc3_hywind.yaml
# Or:  cablebody import examples/system_oc3_hywind.yaml --out oc3.toml
water_depth: 320.0
rho: 1025.0

line_types:
  - name: chain
    diameter: 0.09           # m, the volume-equivalent diameter
    mass_density: 77.7066    # kg/m
    stiffness: 384243000.0   # EA, N
    transverse_drag: 1.6
    tangential_drag: 0.1
    transverse_added_mass: 1.0

points:
  - {name: anchor1, type: fixed, location: [853.87, 0.0, -320.0]}
  - {name: anchor2, type: fixed, location: [-426.935, 739.473112, -320.0]}
  - {name: anchor3, type: fixed, location: [-426.935, -739.473112, -320.0]}
  - {name: fairlead1, type: vessel, location: [5.2, 0.0, -70.0]}
  - {name: fairlead2, type: vessel, location: [-2.6, 4.503332, -70.0]}
  - {name: fairlead3, type: vessel, location: [-2.6, -4.503332, -70.0]}

lines:
  - {name: line1, endA: anchor1, endB: fairlead1, type: chain, length: 902.2}
  - {name: line2, endA: anchor2, endB: fairlead2, type: chain, length: 902.2}
  - {name: line3, endA: anchor3, endB: fairlead3, type: chain, length: 902.2}
