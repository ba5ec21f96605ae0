<?xml version="1.0"?>
<!-- Written by codegen/robots/puma560/make_urdf.py; edit the table there. -->
<!-- The inertias are Armstrong, Khatib and Burdick (1986) as the Robotics Toolbox
     tabulates them, kept as published: link1 has mass 0 and only its inertia about
     joint 1's axis (nothing else of it acts on the chain), and link3's principal
     moments (0.066, 0.086, 0.0125) break the triangle inequality. No rigid body has
     them; nnosc generate warns about both (its strict option: an error). -->
<robot name="puma560" xmlns:nnosc="urn:nnosc:urdf">
  <link name="base_link"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.792527" upper="2.792527" effort="97.6" velocity="4.0"/>
    <dynamics damping="5.801821767950799" friction="25.983606500000004"/>
    <nnosc:joint armature="0.784029968642" stiction="12.991803250000002" stribeck="399.99999999999994"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.0 0.0 0.67183" rpy="1.5707963267948966 0.0 0.0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.35" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.0 0.0 0.67183" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-0.785398" upper="3.926991" effort="186.4" velocity="4.0"/>
    <dynamics damping="9.496868641825" friction="10.6197775"/>
    <nnosc:joint armature="2.324814845" stiction="5.30988875" stribeck="399.99999999999994"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.068 0.006 0.2275" rpy="0.0 0.0 0.0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0.0" ixz="0.0" iyy="0.524" iyz="0.0" izz="0.539"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.926991" upper="0.785398" effort="89.4" velocity="4.0"/>
    <dynamics damping="3.9804259903721997" friction="6.36419655"/>
    <nnosc:joint armature="0.5768733319380001" stiction="3.182098275" stribeck="399.99999999999994"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.0 0.07 0.16415" rpy="-1.5707963267948966 0.0 0.0"/>
      <mass value="4.8"/>
      <inertia ixx="0.066" ixy="0.0" ixz="0.0" iyy="0.086" iyz="0.0" izz="0.0125"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0.0 0.15005" rpy="-1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.919862" upper="2.96706" effort="24.2" velocity="4.0"/>
    <dynamics damping="0.411645229697152" friction="1.06831142"/>
    <nnosc:joint armature="0.19079062612368" stiction="0.53415571" stribeck="399.99999999999994"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.0 1.1634144591899855e-18 0.45080000000000003" rpy="1.5707963267948966 0.0 0.0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018" ixy="0.0" ixz="0.0" iyy="0.0013" iyz="0.0" izz="0.0018"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.0 0.0 0.4318" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.745329" upper="1.745329" effort="20.1" velocity="4.0"/>
    <dynamics damping="0.4272830209354" friction="0.85444524"/>
    <nnosc:joint armature="0.17070629165700002" stiction="0.42722262" stribeck="399.99999999999994"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" ixy="0.0" ixz="0.0" iyy="0.0004" iyz="0.0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-4.642576" upper="4.642576" effort="21.3" velocity="4.0"/>
    <dynamics damping="0.2158232532732" friction="0.55443978"/>
    <nnosc:joint armature="0.19406450566800004" stiction="0.27721989" stribeck="399.99999999999994"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.0 0.032" rpy="0.0 0.0 0.0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015" ixy="0.0" ixz="0.0" iyy="0.00015" iyz="0.0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="flange"/>
</robot>
