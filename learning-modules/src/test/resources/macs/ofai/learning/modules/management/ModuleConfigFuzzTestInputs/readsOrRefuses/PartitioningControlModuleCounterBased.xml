<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.3.3: partitions a space of the ApplicationSpacesModule when 4 new TrajectorySets arrived, checking every second (the spec's example: 10). -->
<LAModule>
  <Type>macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>PartitioningControlModule</ID>
  <Parameters>
    <Parameter name="Threshold">4</Parameter>
    <Parameter name="UpdateInterval">1</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="PartitioningModuleInterface">//127.0.0.1/GraphPartitioner</Parameter>
  </Parameters>
</LAModule>
