# DOPOT stage 2: carry the rope over the obstacle to the clip (both hands).
workspace_parameters:
  max_corner: [1.5, 1.5, 1.5]
  min_corner: [-1.5, -1.5, -1.5]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: ""
group_name: dual_arm
num_planning_attempts: 1
max_velocity_scaling_factor: 0
allowed_planning_time: 10
goal_constraints:
  - position_constraints:
      - link_name: left_panda_hand
        header:
          frame_id: ""
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.001]
          primitive_poses:
            - position: [-0.079962, 0.379987, 0.263403]
              orientation: [0, 0, 0, 1]
        weight: 1
      - link_name: right_panda_hand
        header:
          frame_id: ""
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.001]
          primitive_poses:
            - position: [0.080001, 0.379982, 0.263424]
              orientation: [0, 0, 0, 1]
        weight: 1
    orientation_constraints:
      - link_name: left_panda_hand
        header:
          frame_id: ""
        orientation: [0.999999998, 0.000004534, -0.000009936, -0.000054022]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
      - link_name: right_panda_hand
        header:
          frame_id: ""
        orientation: [-0.000004608, 0.999999972, 0.000238195, -0.000007003]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
start_state:
  joint_state:
    position: [-0.982901, 0.321419, 0.071220, -2.443222, -0.061721, 2.763641, -0.072563, 0.985946, 0.321500, -0.073925, -2.443183, 0.063987, 2.763549, 1.641733, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
