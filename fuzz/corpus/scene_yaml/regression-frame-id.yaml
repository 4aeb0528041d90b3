world:
  collision_objects:
    - id: tray
      header: {frame_id: panda_hand}
      operation: ADD
      primitives: [{type: box, dimensions: [0.2, 0.2, 0.02]}]
      primitive_poses: [{position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}]
