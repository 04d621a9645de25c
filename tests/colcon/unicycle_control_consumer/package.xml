<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- A minimal package of a colcon workspace that uses unicycle_control as robot code would. -->
<package format="3">
  <name>unicycle_control_consumer</name>
  <version>0.2.0</version>
  <description>Parks a unicycle with unicycle_control, found through the workspace.</description>
  <maintainer email="unicycle-control@users.noreply.github.com">unicycle_control developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>unicycle_control</depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
