robot: ../free_beam_3d.urdf
initial:
  floating:
    free: {position: [0.0, .nan, 0.0]}
