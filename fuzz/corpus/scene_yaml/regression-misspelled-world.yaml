wrold:
  collision_objects:
    - id: shelf
      primitives: [{type: box, dimensions: [0.4, 0.8, 0.04]}]
      primitive_poses: [{position: [0.6, 0, 0.3], orientation: [0, 0, 0, 1]}]
