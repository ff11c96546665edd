<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.3.4 (corrected: its own ID, Parameter not Partameter): the channels relevant for the outcome. -->
<LAModule>
  <Type>macs.ofai.learning.modules.RelevantSensorChannelExtractionModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>RelevantSensorChannelExtractionModule</ID>
  <Parameters>
    <Parameter name="Type">OUTCOME</Parameter>
    <Parameter name="ChannelExtractor">macs.ofai.learning.channelExtraction.GraphChannelExtractor</Parameter>
  </Parameters>
</LAModule>
