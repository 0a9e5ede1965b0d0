robot: ../free_beam_3d.urdf
initial:
  floating:
    free: {quaternion: [0.0, 0.0, 0.6, 0.6]}
