robot_state:
  attached_collision_objects:
    - link_name: panda_hand
      object:
        id: cup
        primitives: [{type: cylinder, dimensions: [0.12, 0.04]}]
        primitive_poses: [{position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}]
world:
  collision_objects: []
