machine:
  name: a
  bodies:
    - name: b
      parent: world
      joint: {type: revolute, axis: [0, 0, 1]}
      inertials:
        - {mass_kg: 1, com_m: [0, 0, 0], inertia_kg_m2: {xx: 1, yy: 1, zz: 1, xy: x, xz: 0, yz: 0}}
