# GPIT: from the gear tray (gear grasped) to the insertion pose over the shaft inside the machine.
workspace_parameters:
  max_corner: [1.5, 1.5, 1.5]
  min_corner: [-1.5, -1.5, -1.5]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: ""
group_name: panda_arm
num_planning_attempts: 1
max_velocity_scaling_factor: 0
allowed_planning_time: 10
goal_constraints:
  - position_constraints:
      - link_name: panda_hand
        header:
          frame_id: ""
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.001]
          primitive_poses:
            - position: [0.609995, 0.000001, 0.373429]
              orientation: [0, 0, 0, 1]
        weight: 1
    orientation_constraints:
      - link_name: panda_hand
        header:
          frame_id: ""
        orientation: [0.707106417, 0.707107105, 0.000169861, 0.000170231]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
start_state:
  joint_state:
    position: [1.177971, 0.205465, -0.024292, -2.427186, 0.010164, 2.632584, 0.794637, 0.04, 0.04]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
