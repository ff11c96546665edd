<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- The GraphPartitioner for the robot's behaviours (config/deployments/kurt2-sim.xml): Part POST;
     a DSG must hold a node of the base's own action (bumpers, the runner's safety stop, motor currents,
     wheel speeds), so that
     what only the pose or a wall beside the path has in common is not taken for an outcome. -->
<LAModule>
  <Type>macs.ofai.learning.modules.PartitioningModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>GraphPartitioner</ID>
  <Parameters>
    <Parameter name="Part">POST</Parameter>
    <Parameter name="Partitioner">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>
    <Parameter name="ActionRelatedChannels">bumpers, safety stop, motor current left, motor current right, wheel speed left, wheel speed right</Parameter>
  </Parameters>
</LAModule>
