<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Partitions a space of the robot's ApplicationSpacesModule whenever 50 new TrajectorySets arrived
     in it, checking every 2 seconds (config/deployments/kurt2-sim.xml), and once no new set came for
     10 seconds (the robot stopped: its last applications are learned from too). -->
<LAModule>
  <Type>macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>PartitioningControlModule</ID>
  <Parameters>
    <Parameter name="Threshold">50</Parameter>
    <Parameter name="UpdateInterval">2</Parameter>
    <Parameter name="QuietAfter">10</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="PartitioningModuleInterface">//127.0.0.1/GraphPartitioner</Parameter>
  </Parameters>
</LAModule>
