robot: ../rigid_fixed.urdf
initial:
  floating:
    j2: {position: [0.0, 0.0, 1.0]}
