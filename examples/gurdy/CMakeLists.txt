cmake_minimum_required(VERSION 3.5)
project(gurdy_description NONE)

# A description-only package: nothing is compiled, the robot/, meshes/ and
# launch/ folders are installed into share/gurdy_description. Works with
# ament_cmake (ROS 2) and falls back to catkin (ROS 1).

set(GURDY_DIRS launch meshes robot)

find_package(ament_cmake QUIET)
if(ament_cmake_FOUND)
  install(DIRECTORY ${GURDY_DIRS} DESTINATION share/${PROJECT_NAME})
  ament_package()
else()
  find_package(catkin REQUIRED)
  catkin_package()
  install(DIRECTORY ${GURDY_DIRS} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
