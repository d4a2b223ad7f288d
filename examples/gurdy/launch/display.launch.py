"""ROS 2: show Gurdy in RViz with sliders for its joints.

    ros2 launch gurdy_description display.launch.py [gui:=false] [rviz:=false]

The xacro file is expanded when the launch starts; robot_state_publisher
publishes the TF tree, joint_state_publisher_gui (or the plain
joint_state_publisher when gui:=false) publishes the joint positions.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import Command, LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare


def generate_launch_description():
    xacro_file = PathJoinSubstitution(
        [FindPackageShare('gurdy_description'), 'robot', 'gurdy.urdf.xacro'])
    # value_type=str: the URDF must reach the node as a string, not as YAML.
    robot_description = ParameterValue(Command(['xacro ', xacro_file]), value_type=str)

    gui = LaunchConfiguration('gui')
    rviz = LaunchConfiguration('rviz')

    return LaunchDescription([
        DeclareLaunchArgument('gui', default_value='true',
                              description='Start joint_state_publisher_gui (sliders)'),
        DeclareLaunchArgument('rviz', default_value='true',
                              description='Start rviz2'),

        Node(package='robot_state_publisher',
             executable='robot_state_publisher',
             parameters=[{'robot_description': robot_description}],
             output='screen'),

        Node(package='joint_state_publisher_gui',
             executable='joint_state_publisher_gui',
             condition=IfCondition(gui)),

        Node(package='joint_state_publisher',
             executable='joint_state_publisher',
             condition=UnlessCondition(gui)),

        # In RViz: set Fixed Frame to base_link and add a RobotModel display
        # reading the /robot_description topic.
        Node(package='rviz2',
             executable='rviz2',
             output='screen',
             condition=IfCondition(rviz)),
    ])
