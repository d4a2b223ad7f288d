# Dimensions of the mobile manipulator, in metres and degrees.
base:
  length: 0.6
  width: 0.4
  height: 0.2
mast:
  height: 0.8
  tilt: !degrees 5
sensors:
  - name: front_lidar
    xyz: [0.28, 0.0, 0.15]
  - name: rear_lidar
    xyz: [-0.28, 0.0, 0.15]
