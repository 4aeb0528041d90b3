# PWT stage 5, lower and release: the right arm lowers the glass onto the coaster; the left arm returns to the ready pose.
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
            - position: [-0.092980, -0.000000, 0.590270]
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
            - position: [0.030004, 0.319985, 0.223409]
              orientation: [0, 0, 0, 1]
        weight: 1
    orientation_constraints:
      - link_name: left_panda_hand
        header:
          frame_id: ""
        orientation: [0.999999980, 0.000199082, -0.000000000, 0.000000000]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
      - link_name: right_panda_hand
        header:
          frame_id: ""
        orientation: [0.316485654, 0.948597296, 0.000003728, 0.000000915]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
start_state:
  joint_state:
    position: [0.446260, -0.506546, 0.341452, -2.707554, -1.694531, 2.522875, 0.985864, -0.756170, -0.033091, 0.033358, -2.542732, 0.001872, 2.509653, 0.878092, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
