<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- For colcon / ROS 2 workspaces: a plain CMake package (build_type cmake) that installs the
     headers and the unicycle_control CMake config; its version is version.hpp's (ctest checks). -->
<package format="3">
  <name>unicycle_control</name>
  <version>0.2.0</version>
  <description>Header-only C++17 unicycle controllers after DeVon and Bretl (IROS 2007): kinematic
    and dynamic models, the nonholonomic integrator transforms, the invariant-manifold and
    singularity controllers with the eta switch, a practical mode for limited sampled robots, RK4
    and closed-loop simulation.</description>
  <maintainer email="unicycle-control@users.noreply.github.com">unicycle_control developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <test_depend>catch2</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
