<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.3.2 (corrected: Parameter, not Partameter): a GraphPartitioner on the post-application phase, stored in the space as 'GraphPartitioner'. -->
<LAModule>
  <Type>macs.ofai.learning.modules.PartitioningModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>Partitionnér</ID>
  <Parameters>
    <Parameter name="Part">POST</Parameter>
    <Parameter name="Partitioner">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>
    <!-- Optional, for the GraphPartitioner (DESIGN 5, 6):
    <Parameter name="MinimumSupport">2</Parameter>
    <Parameter name="ActionRelatedChannels">Action A, Index Channel</Parameter>
    <Parameter name="ComparatorPackages">org.example.comparators</Parameter>
    <Parameter name="Threshold:java.lang.Double-Area">0.15</Parameter>
    <Parameter name="Threshold:java.lang.Double-Area:Channel A">0.12</Parameter>
    -->
  </Parameters>
</LAModule>
