<?xml version="1.0"?>
<robot name="graspviz_humanlike_hand">
  <link name="palm">
    <inertial><origin xyz="0.0375 0 0"/><mass value="0.4"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0.0375 -0.0065 0" rpy="0 0 0"/><geometry><box size="0.075 0.085 0.025"/></geometry><material name="c0.85_0.66_0.55_1"><color rgba="0.85 0.66 0.55 1"/></material></visual>
    <collision><origin xyz="0.0375 -0.0065 0" rpy="0 0 0"/><geometry><box size="0.075 0.085 0.025"/></geometry></collision>
  </link>
  <link name="thumb_cmc_abd_link"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="thumb_cmc_abd" type="revolute">
    <parent link="palm"/>
    <child link="thumb_cmc_abd_link"/>
    <origin xyz="0.015 0.03 -0.01" rpy="0 0 0.785398"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.221730" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_metacarpal">
    <inertial><origin xyz="0.0225 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.008" length="0.045"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.008" length="0.045"/></geometry></collision>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.008"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.008"/></geometry></collision>
  </link>
  <joint name="thumb_cmc_flex" type="revolute">
    <parent link="thumb_cmc_abd_link"/>
    <child link="thumb_metacarpal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.261799" upper="1.047198" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_proximal">
    <inertial><origin xyz="0.016 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.016 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0065" length="0.032"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.016 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0065" length="0.032"/></geometry></collision>
    <visual><origin xyz="0.032 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0065"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.032 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0065"/></geometry></collision>
  </link>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_metacarpal"/>
    <child link="thumb_proximal"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.174533" upper="1.047198" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_distal">
    <inertial><origin xyz="0.0125 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0055" length="0.025"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0055" length="0.025"/></geometry></collision>
    <visual><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0055"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0055"/></geometry></collision>
  </link>
  <joint name="thumb_ip" type="revolute">
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <origin xyz="0.032 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.261799" upper="1.396263" effort="5" velocity="3"/>
  </joint>
  <link name="thumb_tip"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
  <link name="index_mcp_abd_link"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="index_mcp_abd" type="revolute">
    <parent link="palm"/>
    <child link="index_mcp_abd_link"/>
    <origin xyz="0.075 0.025 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="5" velocity="3"/>
  </joint>
  <link name="index_proximal">
    <inertial><origin xyz="0.0225 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry></collision>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry></collision>
  </link>
  <joint name="index_mcp" type="revolute">
    <parent link="index_mcp_abd_link"/>
    <child link="index_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="index_medial">
    <inertial><origin xyz="0.0125 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry></collision>
    <visual><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry></collision>
  </link>
  <joint name="index_pip" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_medial"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="index_distal">
    <inertial><origin xyz="0.0115 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry></collision>
    <visual><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry></collision>
  </link>
  <joint name="index_dip" type="revolute">
    <parent link="index_medial"/>
    <child link="index_distal"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="index_tip"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_distal"/>
    <child link="index_tip"/>
    <origin xyz="0.023 0 0" rpy="0 0 0"/>
  </joint>
  <link name="middle_mcp_abd_link"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="middle_mcp_abd" type="revolute">
    <parent link="palm"/>
    <child link="middle_mcp_abd_link"/>
    <origin xyz="0.075 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.174533" upper="0.174533" effort="5" velocity="3"/>
  </joint>
  <link name="middle_proximal">
    <inertial><origin xyz="0.0225 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry></collision>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry></collision>
  </link>
  <joint name="middle_mcp" type="revolute">
    <parent link="middle_mcp_abd_link"/>
    <child link="middle_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="middle_medial">
    <inertial><origin xyz="0.0125 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry></collision>
    <visual><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry></collision>
  </link>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_proximal"/>
    <child link="middle_medial"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="middle_distal">
    <inertial><origin xyz="0.0115 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry></collision>
    <visual><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry></collision>
  </link>
  <joint name="middle_dip" type="revolute">
    <parent link="middle_medial"/>
    <child link="middle_distal"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="middle_tip"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
    <origin xyz="0.023 0 0" rpy="0 0 0"/>
  </joint>
  <link name="ring_mcp_abd_link"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="ring_mcp_abd" type="revolute">
    <parent link="palm"/>
    <child link="ring_mcp_abd_link"/>
    <origin xyz="0.075 -0.02 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="5" velocity="3"/>
  </joint>
  <link name="ring_proximal">
    <inertial><origin xyz="0.0225 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry></collision>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry></collision>
  </link>
  <joint name="ring_mcp" type="revolute">
    <parent link="ring_mcp_abd_link"/>
    <child link="ring_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="ring_medial">
    <inertial><origin xyz="0.0125 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry></collision>
    <visual><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry></collision>
  </link>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_proximal"/>
    <child link="ring_medial"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="ring_distal">
    <inertial><origin xyz="0.0115 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry></collision>
    <visual><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry></collision>
  </link>
  <joint name="ring_dip" type="revolute">
    <parent link="ring_medial"/>
    <child link="ring_distal"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="ring_tip"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_distal"/>
    <child link="ring_tip"/>
    <origin xyz="0.023 0 0" rpy="0 0 0"/>
  </joint>
  <link name="little_mcp_abd_link"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="little_mcp_abd" type="revolute">
    <parent link="palm"/>
    <child link="little_mcp_abd_link"/>
    <origin xyz="0.075 -0.038 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.349066" effort="5" velocity="3"/>
  </joint>
  <link name="little_proximal">
    <inertial><origin xyz="0.0225 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0225 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.005" length="0.045"/></geometry></collision>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><sphere radius="0.005"/></geometry></collision>
  </link>
  <joint name="little_mcp" type="revolute">
    <parent link="little_mcp_abd_link"/>
    <child link="little_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="little_medial">
    <inertial><origin xyz="0.0125 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0125 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.00375" length="0.025"/></geometry></collision>
    <visual><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.025 0 0" rpy="0 0 0"/><geometry><sphere radius="0.00375"/></geometry></collision>
  </link>
  <joint name="little_pip" type="revolute">
    <parent link="little_proximal"/>
    <child link="little_medial"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="little_distal">
    <inertial><origin xyz="0.0115 0 0"/><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.0115 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.0035" length="0.023"/></geometry></collision>
    <visual><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry><material name="c0.93_0.76_0.64_1"><color rgba="0.93 0.76 0.64 1"/></material></visual>
    <collision><origin xyz="0.023 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0035"/></geometry></collision>
  </link>
  <joint name="little_dip" type="revolute">
    <parent link="little_medial"/>
    <child link="little_distal"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="little_tip"><inertial><mass value="0.001"/><inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_distal"/>
    <child link="little_tip"/>
    <origin xyz="0.023 0 0" rpy="0 0 0"/>
  </joint>
</robot>
